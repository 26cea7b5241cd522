// `freecool keys`: prints every case key with its type, default, allowed range and meaning
// (the table of docs/interface.md "Case file"); `--sweep` the keys of a sweep file;
// `--json-schema` the same table as a JSON Schema for editors and validators.
#include <fmt/core.h>

#include <memory>

#include "apps/common.hpp"
#include "apps/json_schema.hpp"
#include "comparisons/sweep_keys.hpp"

namespace freecool::apps {

void register_keys_command(CLI::App& app) {
  auto* command = app.add_subcommand("keys", "list every case-file key with default and range");
  auto markdown = std::make_shared<bool>(false), sweep = std::make_shared<bool>(false),
       schema = std::make_shared<bool>(false);
  command->add_flag("--markdown", *markdown, "print a Markdown table (as in docs/interface.md)");
  command->add_flag("--sweep", *sweep, "the keys of a sweep file instead of a case file");
  command->add_flag("--json-schema", *schema,
                    "print a JSON Schema of the keys (TOML files as JSON objects)")
      ->excludes("--markdown");
  command->callback([markdown, sweep, schema] {
    if (*schema) {
      fmt::print("{}", json_schema(*sweep ? comparisons::sweep_key_docs() : case_key_docs(),
                                   *sweep ? "freecool sweep file" : "freecool case file"));
      return;
    }
    if (*markdown) fmt::print("| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n");
    for (const auto& key : *sweep ? comparisons::sweep_key_docs() : case_key_docs()) {
      if (*markdown)
        fmt::print("| `{}` | {} | `{}` | {} | {} |\n", key.key, key.type, key.default_value,
                   key.allowed, key.doc);
      else
        fmt::print("{:<40} {:<20} default {:<18} allowed {}\n    {}\n", key.key, key.type,
                   key.default_value, key.allowed, key.doc);
    }
  });
}

}  // namespace freecool::apps
