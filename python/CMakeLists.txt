# The Python module `sideswipe` (docs/python.md): pybind11 bindings of the library functions the
# CLI commands call, built as sideswipe<interpreter's extension suffix> into <build>/python/, and
# its tests (tests/python/, run by ctest with the same interpreter).
#
# The interpreter is the system one (/usr/bin/python3, whose Debian packages give numpy and Dask)
# unless Python3_EXECUTABLE is given: a python3 earlier on PATH (pyenv, a virtualenv) may lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB _python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(sideswipe_python MODULE NO_EXTRAS ${_python_sources})
target_link_libraries(sideswipe_python PRIVATE sideswipe_diagnose sideswipe_report sideswipe_options)
target_compile_definitions(sideswipe_python PRIVATE
                           SIDESWIPE_VERSION="${SIDESWIPE_VERSION_STRING}")
set_target_properties(sideswipe_python PROPERTIES OUTPUT_NAME sideswipe
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# tests/python/*_test.py: one ctest each, label `fast`, or `slow` for *_slow_test.py.
if(SIDESWIPE_BUILD_TESTS AND TARGET sideswipe)
  file(GLOB _python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/*_test.py)
  foreach(_test ${_python_tests})
    get_filename_component(_name ${_test} NAME_WE)
    set(_label fast)
    if(_name MATCHES "_slow_test$")
      set(_label slow)
    endif()
    add_test(NAME python.${_name} COMMAND ${Python3_EXECUTABLE} -m unittest -v ${_test}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${_name} PROPERTIES LABELS ${_label} ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SIDESWIPE_BINARY=$<TARGET_FILE:sideswipe>;TMPDIR=${PROJECT_BINARY_DIR}/test-tmp")
  endforeach()
endif()
