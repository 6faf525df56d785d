# scripts/reproduce_table.py's, compare_verdicts.py's and paired_differences.py's unit tests: pytest, under a second, no hopbench
# binary. Included from tests/scripts/CMakeLists.txt once Python3 is found. Registered only where pytest
# imports (Debian's python3-pytest: scripts/setup installs it with HOPBENCH_TEST_PACKAGES=1).
#
# python3-pytest installs for Debian's /usr/bin/python3; when another python3 comes first in PATH (pyenv,
# a venv) and has no pytest, that one is tried next.
set(HOPBENCH_PYTEST_PYTHON "" CACHE FILEPATH "Python that runs the pytest tests (empty: the first that imports pytest)")
set(_pytest_python "${HOPBENCH_PYTEST_PYTHON}")
foreach(_py IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
  if(NOT _pytest_python AND EXISTS "${_py}")
    execute_process(COMMAND "${_py}" -c "import pytest" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_pytest_python "${_py}")
    endif()
  endif()
endforeach()

if(_pytest_python)
  # no .pytest_cache or __pycache__ in the source tree
  add_test(NAME scripts_reproduce_table_pytest
    COMMAND ${_pytest_python} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce_table.py)
  set_tests_properties(scripts_reproduce_table_pytest PROPERTIES TIMEOUT 60 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
  # scripts/compare_verdicts.py (scripts/step-study's reading of compare's verdicts, both directions)
  add_test(NAME scripts_compare_verdicts_pytest
    COMMAND ${_pytest_python} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_verdicts.py)
  set_tests_properties(scripts_compare_verdicts_pytest PROPERTIES TIMEOUT 60 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
  # scripts/paired_differences.py (scripts/step-study's paired intervals; pooling seeds)
  add_test(NAME scripts_paired_differences_pytest
    COMMAND ${_pytest_python} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_paired_differences.py)
  set_tests_properties(scripts_paired_differences_pytest PROPERTIES TIMEOUT 60 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
else()
  message(STATUS "pytest not importable (install python3-pytest): the scripts_*_pytest tests not registered")
endif()
