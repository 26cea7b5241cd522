# pytest suites of the freecool Python package (python/), one CTest test per file, label
# "python". They run the freecool binary of this build on tiny cases, with the package from
# the source tree and FREECOOL_PYTHON as the interpreter.
freecool_require_python_module(pytest python3-pytest)
freecool_require_python_module(gsd.hoomd python3-gsd)
freecool_require_python_module(yaml python3-yaml)
freecool_require_python_module(jsonschema python3-jsonschema)

file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(stem ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" name ${stem})
  add_test(NAME ${name}
           COMMAND ${FREECOOL_PYTHON} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "FREECOOL_BINARY=$<TARGET_FILE:freecool>;PYTHONPATH=${PROJECT_SOURCE_DIR}/python;FREECOOL_PYTHON=${FREECOOL_PYTHON};FREECOOL_SOURCE_DIR=${PROJECT_SOURCE_DIR};FREECOOL_BUILD_DIR=${PROJECT_BINARY_DIR};FREECOOL_CMAKE=${CMAKE_COMMAND};PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()
