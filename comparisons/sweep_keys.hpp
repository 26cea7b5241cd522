// The keys of a sweep file, with type, default, allowed values and meaning: the one list the
// sweep file's reader checks keys against (sweep_spec.cpp), `freecool keys --sweep` prints
// and the sweep-file table of docs/interface.md is generated from.
#pragma once

#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool::comparisons {

// Dotted for the keys of [diagram]; `quick` is the [quick] table.
std::vector<KeyDoc> sweep_key_docs();

// The top-level keys (those without a dot), in table order.
std::vector<std::string> sweep_top_keys();

}  // namespace freecool::comparisons
