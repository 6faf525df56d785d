# The pytest tests of scripts/ (reproduce_table.py, compare_verdicts.py, paired_differences.py):
# under a second each, no hopbench binary. They are always registered: where pytest does not import,
# each of them fails and says what to install (scripts/setup installs Debian's python3-pytest with
# HOPBENCH_TEST_PACKAGES=1, as scripts/test and CI do), so a missing pytest fails the suite.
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
if(NOT _pytest_python)
  message(WARNING "pytest does not import (install the Debian package python3-pytest): the scripts_*_pytest "
                  "tests will fail")
endif()

# hopbench_pytest(NAME FILE): FILE's tests, no .pytest_cache or __pycache__ in the source tree
function(hopbench_pytest name file)
  if(_pytest_python)
    set(cmd ${_pytest_python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  else()
    # one Python statement: a ";" would split the CMake argument
    set(cmd ${Python3_EXECUTABLE} -c "raise SystemExit('FAIL: pytest does not import: install python3-pytest \
(scripts/setup with HOPBENCH_TEST_PACKAGES=1), then configure again')")
  endif()
  add_test(NAME ${name} COMMAND ${cmd})
  set_tests_properties(${name} PROPERTIES TIMEOUT 60 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endfunction()

hopbench_pytest(scripts_reproduce_table_pytest test_reproduce_table.py)
# scripts/compare_verdicts.py (scripts/step-study's reading of compare's verdicts, both directions)
hopbench_pytest(scripts_compare_verdicts_pytest test_compare_verdicts.py)
# scripts/paired_differences.py (scripts/step-study's paired intervals; pooling seeds)
hopbench_pytest(scripts_paired_differences_pytest test_paired_differences.py)
# scripts/feet_tuned.py (the fair foot comparison's ranking after hopbench tune)
hopbench_pytest(scripts_feet_tuned_pytest test_feet_tuned.py)
# scripts/repro_tuned.py (docs/reproduction.md's rows of the feet at their own tuning, from a tune folder)
hopbench_pytest(scripts_repro_tuned_pytest test_repro_tuned.py)
# scripts/repro_c_features.py (docs/reproduction.md's rows of foot C's features one at a time)
hopbench_pytest(scripts_repro_c_features_pytest test_repro_c_features.py)
# scripts/check-sizes (the layout's limits: 600 lines a file, 80 a function), on planted sources
hopbench_pytest(scripts_check_sizes_pytest test_check_sizes.py)
