freecool_test(cli_test SOURCES cli_test.cpp LIBS freecool_core)
