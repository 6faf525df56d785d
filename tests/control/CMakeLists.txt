# tests of src/control/: the controller, the anti-slip layer and the control loop, without ODE
# (the test links hopcontrol alone: the build proves that the controller needs no physics engine)
hopbench_test(controller_tests SEES control
  SOURCES controller_laws_test.cpp anti_slip_test.cpp control_loop_test.cpp ground_angle_test.cpp
  LIBS hopcontrol)
