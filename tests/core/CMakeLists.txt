freecool_test(core_test SOURCES kinetic_test.cpp case_test.cpp h5_test.cpp LIBS freecool_core)
freecool_test(core_geometry_test SOURCES geometry_test.cpp LIBS freecool_core)
freecool_test(core_case_identity_test SOURCES case_identity_test.cpp LIBS freecool_core)
