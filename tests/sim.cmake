# tests of the sim module (owner: simulator)
hopbench_test(controller_tests
  SOURCES controller_laws_test.cpp controller_anti_slip_test.cpp
  LIBS hopcore)
hopbench_test(sim_tests
  SOURCES sim_physics_test.cpp sim_run_test.cpp
  LIBS hopcore)
