# tests of src/config/: key table, TOML reader, --set, resolved-config writer
hopbench_test(config_test SEES config SOURCES config_test.cpp config_input_test.cpp renamed_keys_test.cpp unit_comments_test.cpp set_number_test.cpp LIBS hopconfig)
