// Case keys set on a resolved case as real keys: the case text read as a TOML table, the keys
// set, and the text parsed and validated again (core/case.hpp), so the result is a case like
// any other, with a complete text that a stage reads back to the same Case.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/case.hpp"

namespace freecool::comparisons {

struct CaseKey {
  std::string key;  // dotted, e.g. "output.snapshots_tau"
  std::variant<std::int64_t, double, std::string, std::vector<double>> value;
};

// `base` with `keys` set (InputError, as for a case file, when a key or value is not allowed).
// The name stays the base's.
Case with_case_keys(const Case& base, const std::vector<CaseKey>& keys);

// Writes the case text to `file` atomically: `freecool <stage> FILE` runs exactly this case.
void write_case_file(const std::filesystem::path& file, const Case& run_case);

}  // namespace freecool::comparisons
