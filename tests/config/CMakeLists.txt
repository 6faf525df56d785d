# tests of src/config/: key table, TOML reader, --set, resolved-config writer
hopbench_test(config_test SOURCES config_test.cpp config_input_test.cpp set_number_test.cpp LIBS hopconfig)
