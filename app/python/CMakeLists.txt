# The Python module `passage` (pybind11): passage.plan, passage.evaluate,
# passage.Passage and passage.dask over passage_core. Built into
# <build>/app/python/passage, which is what PYTHONPATH names to import it
# from the build tree (the tests in tests/python do so).
if(PASSAGE_SANITIZE OR PASSAGE_BUILD_FUZZ)
  message(STATUS "Python module passage: not built with sanitizers (the interpreter would need them preloaded)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "PASSAGE_BUILD_PYTHON: the Python module is not built: it needs pybind11 and the Python headers "
                  "(Debian: apt-get install pybind11-dev python3-dev); -DPASSAGE_BUILD_PYTHON=OFF silences this.")
  return()
endif()
message(STATUS "Python module passage: for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(PASSAGE_PYTHON_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "Where the built package passage/ is")
pybind11_add_module(_passage module.cpp JsonObjects.cpp JsonObjects.h Interruptible.h Bindings.cpp Bindings.h
                     BatchBindings.cpp)
target_link_libraries(_passage PRIVATE passage_core)
set_target_properties(_passage PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/passage"
                                          AUTOMOC OFF)

# The pure-Python part beside the binary module; configure_file copies again
# when a source changes.
foreach(py __init__.py dask.py)
  configure_file(passage/${py} "${CMAKE_CURRENT_BINARY_DIR}/passage/${py}" COPYONLY)
endforeach()

# Not in the .deb (packaging/): installed on request, e.g.
# cmake --install <build> --component python, into the interpreter's site-packages.
install(TARGETS _passage LIBRARY DESTINATION "${Python3_SITEARCH}/passage" COMPONENT python EXCLUDE_FROM_ALL)
install(FILES passage/__init__.py passage/dask.py DESTINATION "${Python3_SITEARCH}/passage"
        COMPONENT python EXCLUDE_FROM_ALL)

if(PASSAGE_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(WARNING "tests/python not registered: ${Python3_EXECUTABLE} has no pytest (Debian: apt-get install "
                    "python3-pytest; or -DPython3_EXECUTABLE=/usr/bin/python3 for the system's)")
  else()
    # The module's tests, and the Dask ones (which need python3-distributed) on their own.
    set(tests_dir "${CMAKE_SOURCE_DIR}/tests/python")
    add_test(NAME python_module COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
             "${tests_dir}/test_plan.py" "${tests_dir}/test_evaluate.py" "${tests_dir}/test_interrupt.py")
    set(python_tests python_module)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import distributed" RESULT_VARIABLE no_dask
                    OUTPUT_QUIET ERROR_QUIET)
    if(no_dask)
      message(WARNING "tests/python/test_dask.py not registered: ${Python3_EXECUTABLE} has no Dask distributed "
                      "(Debian: apt-get install python3-distributed)")
    else()
      add_test(NAME python_dask COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
               "${tests_dir}/test_dask.py")
      list(APPEND python_tests python_dask)
    endif()
    set_tests_properties(${python_tests} PROPERTIES
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PASSAGE_CLI_PATH=$<TARGET_FILE:passage-cli>;PASSAGE_TEST_DATA_DIR=${CMAKE_SOURCE_DIR}/tests/data"
      TIMEOUT 600)
  endif()
endif()
