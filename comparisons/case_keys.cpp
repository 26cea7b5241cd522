// Setting keys on a resolved case through its TOML table (see case_keys.hpp).
#include "comparisons/case_keys.hpp"

#include <toml++/toml.h>

#include <sstream>

#include "core/h5.hpp"

namespace freecool::comparisons {

namespace {

toml::table& section_table(toml::table& root, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    throw InputError("case key '" + key + "': expected section.name");
  const auto section = key.substr(0, dot);
  if (!root.contains(section)) root.insert(section, toml::table{});
  auto* table = root[section].as_table();
  if (!table) throw InputError("case key '" + key + "': [" + section + "] is not a table");
  return *table;
}

void set_key(toml::table& root, const CaseKey& key) {
  auto& table = section_table(root, key.key);
  const auto name = key.key.substr(key.key.find('.') + 1);
  std::visit(
      [&](const auto& value) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          toml::array array;
          for (double x : value) array.push_back(x);
          table.insert_or_assign(name, std::move(array));
        } else {
          table.insert_or_assign(name, value);
        }
      },
      key.value);
}

}  // namespace

Case with_case_keys(const Case& base, const std::vector<CaseKey>& keys) {
  toml::table root = toml::parse(base.text, base.name);
  for (const auto& key : keys) set_key(root, key);
  std::ostringstream text;
  text << root;
  Case result = parse_case(text.str(), base.name);
  result.name = base.name;
  return result;
}

void write_case_file(const std::filesystem::path& file, const Case& run_case) {
  h5::write_file_atomically(file, run_case.text);
}

}  // namespace freecool::comparisons
