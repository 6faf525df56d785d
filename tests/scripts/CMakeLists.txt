# tests of scripts/ (Python): fast, not labelled paper
# scripts/stance_stats.py (the leg-stop figures of docs/controller.md)
add_test(NAME "scripts: stance_stats counts stances and those reaching the lower stop"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stance_stats_test.py
          $<TARGET_FILE:hopbench> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/stance-stats-test)
set_tests_properties("scripts: stance_stats counts stances and those reaching the lower stop" PROPERTIES TIMEOUT 120)
# scripts/nightly_figures.py (docs/nightly.md): on a small batch, the page's figures are the batches'
set(_nf "scripts: nightly_figures writes the batches' own figures, reuses finished batches, refuses a page it did not write")
add_test(NAME "${_nf}"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/nightly_figures_test.py
          $<TARGET_FILE:hopbench> $<TARGET_FILE_DIR:hopbench_power> ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/nightly-figures-test)
set_tests_properties("${_nf}" PROPERTIES TIMEOUT 300)
# the project's own sources within the layout's limits (scripts/check-sizes: 600 lines a file, 80 a
# function); it names each file and function over them
add_test(NAME layout_sizes COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-sizes ${CMAKE_SOURCE_DIR})
# the pytest tests of scripts/: registered whether or not pytest imports (then they fail)
include(${CMAKE_CURRENT_SOURCE_DIR}/pytest_tests.cmake)
