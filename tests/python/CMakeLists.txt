# The Python module's tests (pytest from Debian's python3-pytest): the module against the command
# line, run with the module of this build. Label: python (unit speed).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                RESULT_VARIABLE _exoguard_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(_exoguard_pytest_missing)
  message(FATAL_ERROR "The Python module's tests need pytest and NumPy for ${Python_EXECUTABLE}: "
                      "apt-get install python3-pytest python3-numpy (or configure with -DEXOGUARD_BUILD_PYTHON=OFF)")
endif()
add_test(NAME python_module
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES LABELS "unit;python" TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EXOGUARD_CLI=$<TARGET_FILE:exoguard>;EXOGUARD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
