# tests of src/util/: the random generator, the angle conversions, the held stop signals
hopbench_test(hopbench_util_tests SEES util
  SOURCES rng_test.cpp units_test.cpp signals_test.cpp
  LIBS hoputil
  LABELS util)
