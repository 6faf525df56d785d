# tests of the config, CLI and batch runner (owner: lead)
hopbench_test(config_test SOURCES config_test.cpp LIBS hopcore)
