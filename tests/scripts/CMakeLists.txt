# tests of scripts/ (Python): fast, not labelled paper
# scripts/stance_stats.py (the leg-stop figures of docs/controller.md)
add_test(NAME "scripts: stance_stats counts stances and those reaching the lower stop"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stance_stats_test.py
          $<TARGET_FILE:hopbench> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/stance-stats-test)
set_tests_properties("scripts: stance_stats counts stances and those reaching the lower stop" PROPERTIES TIMEOUT 120)
# the pytest tests of scripts/: registered whether or not pytest imports (then they fail)
include(${CMAKE_CURRENT_SOURCE_DIR}/pytest_tests.cmake)
