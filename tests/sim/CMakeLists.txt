# tests of src/sim/ and src/model/: contact physics, the run loop, falls, determinism
hopbench_test(sim_tests SOURCES physics_test.cpp run_test.cpp flight_step_test.cpp LIBS hopbatch)
