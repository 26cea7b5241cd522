// The stored case of a result file against the requested one (stored_case.hpp).
#include "comparisons/stored_case.hpp"

#include <exception>

#include "core/h5.hpp"

namespace freecool::comparisons {

std::vector<KeyDifference> stored_case_differences(const std::filesystem::path& result_file,
                                                   const Case& now) {
  std::string stored;
  try {
    h5::InputFile file(result_file);
    if (!file.has_attribute("case")) return {{"case", "not stored", "the requested case"}};
    stored = file.read_string_attribute("case");
  } catch (const std::exception&) {
    return {{"case", "unreadable", "the requested case"}};
  }
  return result_differences(stored, now);
}

}  // namespace freecool::comparisons
