# The Python module `cagekit` (pybind11): core's generate, evaluate, deformer and mesh files on
# numpy arrays. Built into build/python/ (PYTHONPATH=build/python). Without pybind11 it is skipped
# with a message; scripts/deps.sh installs it (pybind11-dev, python3-dev, python3-numpy).

# Debian's interpreter, not one earlier on PATH (a pyenv shim without numpy, say): the module is
# for /usr/bin/python3 and Blender's Python, both Debian's 3.11.
if(EXISTS /usr/bin/python3)
  if(NOT DEFINED PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the cagekit module")
  endif()
  if(NOT DEFINED Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the cagekit module")
  endif()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "cagekit: pybind11 not found, the Python module is skipped (apt-get install pybind11-dev python3-dev)")
  return()
endif()

# The module is a shared object, so the static core must be position independent.
set_target_properties(core PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(cagekit-python MODULE
  cagekit_module.cpp       # the module: functions, the Deformer class, docstrings, errors
  array_conversion.cpp     # numpy arrays <-> Points/Triangles, with the checks and their messages
  generate_keywords.cpp    # generate's keyword arguments -> GenerateOptions, checked as the CLI does
)
target_link_libraries(cagekit-python PRIVATE core)
set_target_properties(cagekit-python PROPERTIES
  OUTPUT_NAME cagekit
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
set(CAGEKIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the cagekit module is built")

if(CAGEKIT_BUILD_TESTS)
  enable_testing()
  set(CAGEKIT_PYTEST_ENV
    PYTHONPATH=${CMAKE_BINARY_DIR}/python
    CAGEKIT_CLI=$<TARGET_FILE:cagekit-cli>
    CAGEKIT_DATA_DIR=${CAGEKIT_DATA_DIR}
    CAGEKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR})
  # The module against cagekit-cli: the same cage bit for bit, evaluate, both deformers, bad arrays.
  add_test(NAME python_module
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_module.py)
  # examples/cage_dataset.py on a LocalCluster of 2 workers: a corrupt model, a rerun that resumes.
  add_test(NAME python_dataset
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_dataset.py)
  set_tests_properties(python_module python_dataset PROPERTIES
    ENVIRONMENT "${CAGEKIT_PYTEST_ENV}" LABELS python TIMEOUT 300)
  add_dependencies(cagekit-python cagekit-cli)  # the tests run the CLI beside the module
endif()
