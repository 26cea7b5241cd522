// Whether a finished result file (theory.h5, particles.h5, hydro.h5, comparison.h5, ...) was
// made from the case requested now: the case text stored in its `case` attribute compared
// key by key (core/case_identity.hpp result_differences). Used by compare --reuse and sweeps.
#pragma once

#include <filesystem>
#include <vector>

#include "core/case_identity.hpp"

namespace freecool::comparisons {

// The keys in which the file's stored case differs from `now`; empty: the same case. A file
// that cannot be read or has no stored case is one difference named "case".
std::vector<KeyDifference> stored_case_differences(const std::filesystem::path& result_file,
                                                   const Case& now);

}  // namespace freecool::comparisons
