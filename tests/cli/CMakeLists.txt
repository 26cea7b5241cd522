freecool_test(cli_test SOURCES cli_test.cpp LIBS freecool_core)
freecool_test(cli_key_table_test SOURCES key_table_test.cpp)
freecool_test(cli_run_folder_test SOURCES run_folder_test.cpp LIBS freecool_core)
