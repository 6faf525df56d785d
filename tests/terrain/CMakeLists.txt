# tests of terrain/: generator, determinism, file I/O, CGAL geometry
find_package(Threads REQUIRED)
hopbench_test(hopbench_terrain_tests SEES terrain
  SOURCES generator_test.cpp determinism_test.cpp io_test.cpp geometry_test.cpp difficulty_test.cpp file_input_test.cpp
          output_files_test.cpp
  LIBS hopterrain Threads::Threads
  LABELS terrain)
