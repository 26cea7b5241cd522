// A JSON Schema (draft 2020-12) of a TOML file's keys, made from the same key table that
// checks the file (`freecool keys`): nested objects for the dotted keys, no other keys
// allowed, types, defaults, the required keys, and the ranges and choices that the table states
// in a form a schema can hold (`lo < x <= hi`, `x > lo`, `"a", "b" or "c"`, `2 or 3`, integer
// or "auto"). Anything else stays in the key's description, which is the table's text; the
// program's own checks remain the authority.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/case.hpp"

namespace freecool::apps {

std::string json_schema(const std::vector<KeyDoc>& keys, std::string_view title);

}  // namespace freecool::apps
