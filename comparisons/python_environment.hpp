// Where freecool's Python parts are, for the programs the binary runs with Python (the report
// scripts, `freecool export`): the interpreter, the report scripts and the freecool Python
// package, taken from an installation beside the binary, else from the source tree.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace freecool::comparisons {

// The interpreter: $FREECOOL_PYTHON, else the FREECOOL_PYTHON chosen at configure time (CMake
// cache variable, default /usr/bin/python3). A name without '/' is looked up on PATH. Throws
// InputError naming the variable and its value when that is no executable file.
std::filesystem::path python_interpreter();

// The folder holding the freecool package (`freecool/__init__.py`): <prefix>/<python dir> of
// an installation whose <prefix>/<bin dir> holds this binary, else the source tree's python/.
std::filesystem::path python_package_directory();

// The report scripts' folder: $FREECOOL_REPORT_DIR, else <prefix>/share/freecool/report of an
// installation, else the source tree's comparisons/report/.
std::filesystem::path report_script_directory();

// PYTHONPATH with python_package_directory() first (the rest as it was), so that a Python
// program started from here imports this build's freecool package.
std::string python_path_with_package();

// {interpreter, arguments...} with PYTHONPATH set for this process and its children.
std::vector<std::string> python_command(const std::vector<std::string>& arguments);

}  // namespace freecool::comparisons
