# The `exoguard` Python module (pybind11 from Debian): the package python/exoguard/ and the
# extension _exoguard, assembled in build/python/ so that
#   PYTHONPATH=build/python python3 -c "import exoguard"
# works after the build. On top of the libraries, beside the CLI (nothing depends on it).
pybind11_add_module(_exoguard bindings.cpp)
target_link_libraries(_exoguard PRIVATE exoguard::tasks_recovery exoguard::tasks_walk exoguard::model exoguard::config)
exoguard_target_defaults(_exoguard)
set(EXOGUARD_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/exoguard)
set_target_properties(_exoguard PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EXOGUARD_PYTHON_DIR})
set(_py_sources __init__.py envs.py)
foreach(f ${_py_sources})
  configure_file(exoguard/${f} ${EXOGUARD_PYTHON_DIR}/${f} COPYONLY)
endforeach()
