# tests of the terrain module
find_package(Threads REQUIRED)
hopbench_test(hopbench_terrain_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/terrain_generator_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/terrain_determinism_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/terrain_io_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/terrain_geometry_test.cpp
  LIBS hopterrain Threads::Threads
  LABELS terrain)
