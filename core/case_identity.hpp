// Which case keys define the physics of a result (a particle or hydro run), and the one check
// that a result about to be continued (--resume) or reused (compare --reuse, sweeps) belongs
// to the case at hand. Every other key is run control (stop conditions, checkpoint interval).
// A finished result is reused only if its stored case matches in every key that shapes it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/case.hpp"

namespace freecool {

enum class ResultKind { particles, hydro };

// The dotted keys that must agree for a result of this kind, in schema order.
std::vector<std::string> physics_keys(ResultKind kind);

// A physics key whose value differs, with both values as the case file writes them.
struct KeyDifference {
  std::string key, saved, now;
};
std::vector<KeyDifference> physics_differences(const Case& saved, const Case& now,
                                               ResultKind kind);

// Every key whose value differs between a finished result's stored case text and the case
// requested now: all keys of the case (physics and run control: stop conditions, seed,
// snapshots), except run.checkpoint_wall_seconds, which never changes a result. A key present
// in one only counts as differing; unreadable stored text is one difference named "case".
std::vector<KeyDifference> result_differences(std::string_view stored_text, const Case& now);

// The keys result_differences compares, as canonical text ("key = value" lines in key order,
// numbers in the shortest exact form): two cases have the same text exactly when
// result_differences finds no difference between them, so it names a result (sweep folders).
std::string result_identity(const Case& c);

// "KEY was A, is now B; ..." for a message.
std::string describe(const std::vector<KeyDifference>& differences);

// Throws InputError "<context>: <what> belongs to a different case (KEY was A, is now B; ...)"
// naming every differing key, if there is one.
void require_same_physics(const Case& saved, const Case& now, ResultKind kind,
                          std::string_view context, std::string_view what);

}  // namespace freecool
