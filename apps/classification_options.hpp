// The classification criteria on the command line, shared by `compare` (the states of a run)
// and `sweep` (the states decided at collection, also of a finished sweep): --cluster-threshold,
// --shear-threshold, --band-threshold, --modes, --persistence (comparisons/classification.hpp,
// comparisons/state_history.hpp). Out-of-range values exit 2 naming the option and the range.
#pragma once

#include <CLI/CLI.hpp>

#include "comparisons/classification.hpp"

namespace freecool::apps {

void add_classification_options(CLI::App& command, comparisons::ClassificationCriteria& criteria);

}  // namespace freecool::apps
