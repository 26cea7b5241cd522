// JSON Schema of the key tables (see json_schema.hpp).
#include "apps/json_schema.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <regex>

namespace freecool::apps {
namespace {

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", int(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A number of the table's text as JSON, or empty if it is none (e.g. "2^63").
std::string json_number(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty() ? text : std::string();
}

// The bounds of "lo op x op hi", "x op lo" or "values lo op x op hi" as schema members.
std::vector<std::string> bounds(const std::string& allowed) {
  static const std::regex two_sided(R"re(^(?:values )?(-?[0-9.e+-]+) (<=?) \S+ (<=?) (-?[0-9.e+-]+)$)re");
  static const std::regex one_sided(R"re(^(?:values )?\S+ (>=?) (-?[0-9.e+-]+)$)re");
  std::smatch m;
  std::vector<std::string> out;
  if (std::regex_match(allowed, m, two_sided)) {
    const auto lo = json_number(m[1]), hi = json_number(m[4]);
    if (lo.empty() || hi.empty()) return {};
    out.push_back(fmt::format("\"{}\": {}", m[2] == "<" ? "exclusiveMinimum" : "minimum", lo));
    out.push_back(fmt::format("\"{}\": {}", m[3] == "<" ? "exclusiveMaximum" : "maximum", hi));
  } else if (std::regex_match(allowed, m, one_sided)) {
    const auto lo = json_number(m[2]);
    if (lo.empty()) return {};
    out.push_back(fmt::format("\"{}\": {}", m[1] == ">" ? "exclusiveMinimum" : "minimum", lo));
  }
  return out;
}

// The quoted choices of `"a", "b" or "c"`, or the integers of `2 or 3`.
std::vector<std::string> choices(const std::string& allowed) {
  static const std::regex strings(R"re(^"[^"]*"(?:(?:, | or )"[^"]*")+$)re");
  static const std::regex integers(R"re(^-?[0-9]+(?: or -?[0-9]+)+$)re");
  static const std::regex token(R"re("[^"]*"|-?[0-9]+)re");
  if (!std::regex_match(allowed, strings) && !std::regex_match(allowed, integers)) return {};
  std::vector<std::string> out;
  for (std::sregex_iterator it(allowed.begin(), allowed.end(), token), end; it != end; ++it)
    out.push_back(it->str());
  return out;
}

std::string type_of(const std::string& type) {
  if (type.find("array") != std::string::npos) return "array";
  if (type.find("integer") != std::string::npos) return "integer";
  if (type.find("number") != std::string::npos || type.find("float") != std::string::npos)
    return "number";
  if (type.find("bool") != std::string::npos || type.find("Bool") != std::string::npos)
    return "boolean";
  if (type.find("table") != std::string::npos) return "object";
  return "string";
}

std::string item_type_of(const std::string& type) {
  if (type.find("integer") != std::string::npos) return "integer";
  if (type.find("string") != std::string::npos) return "string";
  return "number";
}

// The schema of one key, as the members of its JSON object.
std::string key_schema(const KeyDoc& key) {
  std::vector<std::string> members;
  const std::string type = type_of(key.type);
  const auto range = bounds(key.allowed);
  const auto choice = choices(key.allowed);
  const bool or_auto = key.type.find("\"auto\"") != std::string::npos;
  // "X or array of Xs" (a count or a list, as the sweep's seeds): either form.
  static const std::regex scalar_or_array(R"re(^(\w+) or array of \w+$)re");
  std::smatch scalar;
  if (std::regex_match(key.type, scalar, scalar_or_array)) {
    const std::string item = type_of(scalar[1]);
    members.push_back(fmt::format(
        "\"anyOf\": [{{\"type\": \"{0}\"}}, {{\"type\": \"array\", \"items\": {{\"type\": \"{0}\"}}}}]",
        item));
  } else if (or_auto) {
    std::string integer = "{\"type\": \"integer\"";
    static const std::regex with_auto(R"re(^(.*) or "auto"$)re");
    std::smatch m;
    if (std::regex_match(key.allowed, m, with_auto))
      for (const auto& b : bounds(m[1])) integer += ", " + b;
    members.push_back(fmt::format("\"anyOf\": [{}}}, {{\"const\": \"auto\"}}]", integer));
  } else if (type == "array") {
    std::string items = fmt::format("{{\"type\": \"{}\"", item_type_of(key.type));
    for (const auto& b : range) items += ", " + b;
    members.push_back("\"type\": \"array\"");
    members.push_back("\"items\": " + items + "}");
  } else {
    members.push_back(fmt::format("\"type\": \"{}\"", type));
    for (const auto& b : range) members.push_back(b);
    if (!choice.empty()) {
      std::string list;
      for (const auto& c : choice) list += (list.empty() ? "" : ", ") + c;
      members.push_back("\"enum\": [" + list + "]");
    }
  }
  members.push_back("\"description\": " +
                    json_string(fmt::format("{} (allowed: {}; default: {})", key.doc, key.allowed,
                                       key.default_value)));
  std::string out = "{";
  for (std::size_t i = 0; i < members.size(); ++i) out += (i ? ", " : "") + members[i];
  return out + "}";
}

// A tree of tables: each node holds its keys and its sub-tables, in the table's order.
struct Table {
  std::vector<std::pair<std::string, std::string>> keys;  // name, schema
  std::vector<std::string> required;
  std::vector<std::pair<std::string, std::unique_ptr<Table>>> tables;
  Table& table(const std::string& name) {
    for (auto& [n, t] : tables)
      if (n == name) return *t;
    tables.emplace_back(name, std::make_unique<Table>());
    return *tables.back().second;
  }
};

std::string object_schema(const Table& table, const std::string& indent) {
  std::string properties;
  const auto add = [&](const std::string& name, const std::string& schema) {
    properties += fmt::format("{}{}  {}: {}", properties.empty() ? "" : ",\n", indent,
                              json_string(name), schema);
  };
  for (const auto& [name, schema] : table.keys) add(name, schema);
  for (const auto& [name, sub] : table.tables) add(name, object_schema(*sub, indent + "  "));
  // A table with required keys is required itself.
  std::vector<std::string> names = table.required;
  for (const auto& [name, sub] : table.tables)
    if (!sub->required.empty()) names.push_back(name);
  std::string required;
  for (const auto& r : names) required += (required.empty() ? "" : ", ") + json_string(r);
  return fmt::format("{{\"type\": \"object\", \"additionalProperties\": false,{}\n{}\"properties\": {{\n{}\n{}}}}}",
                     required.empty() ? "" : " \"required\": [" + required + "],", indent,
                     properties, indent);
}

}  // namespace

std::string json_schema(const std::vector<KeyDoc>& keys, std::string_view title) {
  Table root;
  for (const auto& key : keys) {
    Table* table = &root;
    std::string name = key.key;
    for (auto dot = name.find('.'); dot != std::string::npos; dot = name.find('.')) {
      table = &table->table(name.substr(0, dot));
      name = name.substr(dot + 1);
    }
    if (key.type.find("table") != std::string::npos) {
      // A table of other keys (a sweep's [quick]): any of the top-level keys.
      table->keys.emplace_back(name, "{\"type\": \"object\", \"description\": " +
                                         json_string(key.doc) + "}");
      continue;
    }
    table->keys.emplace_back(name, key_schema(key));
    if (key.default_value == "required") table->required.push_back(name);
  }
  std::string body = object_schema(root, "");
  // The root object carries the schema's identity.
  return fmt::format("{{\"$schema\": \"https://json-schema.org/draft/2020-12/schema\", "
                     "\"title\": {},\n {}\n",
                     json_string(title), body.substr(1));
}

}  // namespace freecool::apps
