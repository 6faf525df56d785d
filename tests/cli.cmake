# tests of the config, CLI and batch runner (owner: lead)
hopbench_test(config_test SOURCES config_test.cpp LIBS hopcore)
hopbench_test(batch_test SOURCES batch_test.cpp LIBS hopcore)
add_dependencies(batch_test hopbench)
