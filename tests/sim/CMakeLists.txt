# tests of src/sim/ and src/model/: contact physics, the run loop, falls, determinism
hopbench_test(sim_tests SEES sim SOURCES physics_test.cpp run_test.cpp flight_step_test.cpp joint_stops_test.cpp touchdown_test.cpp slip_speed_test.cpp restitution_test.cpp cone_ground_test.cpp LIBS hopsim hopmodel)
