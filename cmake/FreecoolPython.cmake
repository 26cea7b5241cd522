# The Python side of freecool: the interpreter the report scripts, `freecool export` and the
# Python tests run with (FREECOOL_PYTHON; $FREECOOL_PYTHON overrides it when freecool runs),
# where `cmake --install` puts the Python package, and a check that the interpreter has the
# Debian packages freecool's Python code imports (naming the one to install otherwise).
include_guard(GLOBAL)
include(GNUInstallDirs)

set(FREECOOL_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python 3 interpreter with numpy, h5py and matplotlib (reports, freecool export, Python tests)")
set(FREECOOL_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE PATH
    "Folder, relative to the install prefix, for the freecool Python package")
set(FREECOOL_INSTALL_REPORTDIR "${CMAKE_INSTALL_DATADIR}/freecool/report")

# freecool_require_python_module(MODULE DEBIAN_PACKAGE): stops configuration unless
# FREECOOL_PYTHON imports MODULE.
function(freecool_require_python_module module debian_package)
  execute_process(COMMAND ${FREECOOL_PYTHON} -c "import ${module}"
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR
      "freecool needs the Python module ${module} for FREECOOL_PYTHON=${FREECOOL_PYTHON}.\n"
      "Install it with:  apt-get install ${debian_package}\n"
      "(or run scripts/setup.sh; or point -DFREECOOL_PYTHON at an interpreter that has it).")
  endif()
endfunction()

if(NOT EXISTS "${FREECOOL_PYTHON}")
  message(FATAL_ERROR "FREECOOL_PYTHON=${FREECOOL_PYTHON} does not exist; allowed: the path "
                      "of a Python 3 interpreter (Debian: /usr/bin/python3, apt-get install python3)")
endif()
freecool_require_python_module(numpy python3-numpy)
freecool_require_python_module(h5py python3-h5py)
freecool_require_python_module(matplotlib python3-matplotlib)
