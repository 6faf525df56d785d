# tests of the paper's findings (owner: paper): each runs one scenario of data/scenarios/ with the
# hopbench executable and checks the measured claims (tests/paper_check.py, scripts/reproduce_table.py)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(scenario hill-climb hill-climb-default-gains hill-climb-wet slippery feet hill-climb-bumper
          slippery-bumper feet-bumper)
    string(REPLACE "-" "_" test_name "paper_${scenario}")
    add_test(NAME ${test_name}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/paper_check.py ${scenario}
              $<TARGET_FILE:hopbench> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/paper-out)
    set_tests_properties(${test_name} PROPERTIES LABELS paper TIMEOUT 600)
  endforeach()
  # scripts/stance_stats.py (the leg hard-stop figures of docs/controller.md): fast, not labelled paper
  add_test(NAME "scripts: stance_stats counts stances and those reaching the lower stop"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stance_stats_test.py
            $<TARGET_FILE:hopbench> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/stance-stats-test)
  set_tests_properties("scripts: stance_stats counts stances and those reaching the lower stop" PROPERTIES TIMEOUT 120)
endif()
