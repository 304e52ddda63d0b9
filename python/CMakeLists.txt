# The Python module `trispace` (pybind11, for Debian's /usr/bin/python3). The library never
# includes this folder; without pybind11 it is skipped with a message.
#   build:   BUILD/python/trispace/ is an importable package (PYTHONPATH=BUILD/python)
#   install: cmake --install puts the package in site-packages (TRISPACE_PYTHON_INSTALL_DIR)
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, not a python3 that comes first on PATH
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "trispace: pybind11 not found, skipping the Python module (Debian: pybind11-dev python3-dev python3-numpy)")
  return()
endif()
message(STATUS "trispace: Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

set(PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/trispace)
file(GLOB MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# No link-time optimisation: the time is spent in the library, and LTO would only lengthen the link.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(trispace_python ${MODULE_SOURCES})
target_link_libraries(trispace_python PRIVATE trispace::trispace)
target_compile_options(trispace_python PRIVATE -Wall -Wextra)
set_target_properties(trispace_python PROPERTIES OUTPUT_NAME _trispace LIBRARY_OUTPUT_DIRECTORY ${PACKAGE_DIR})

# The pure-Python part of the package, copied beside the module at build time.
file(GLOB PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trispace/*.py)
set(PACKAGE_COPIES)
foreach(f ${PACKAGE_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${PACKAGE_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${PACKAGE_DIR}/${name}
                     DEPENDS ${f} COMMENT "Copying python/trispace/${name}")
  list(APPEND PACKAGE_COPIES ${PACKAGE_DIR}/${name})
endforeach()
add_custom_target(trispace_python_package ALL DEPENDS ${PACKAGE_COPIES})
add_dependencies(trispace_python trispace_python_package)

# site-packages relative to the install prefix (Debian: lib/python3.11/dist-packages, which
# /usr/bin/python3 reads under /usr/local).
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '@', 'base': '@'}); print(p[2:].removeprefix('local/'))"
  OUTPUT_VARIABLE DEFAULT_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TRISPACE_PYTHON_INSTALL_DIR ${DEFAULT_INSTALL_DIR} CACHE STRING
    "Where cmake --install puts the trispace Python package (relative to CMAKE_INSTALL_PREFIX, or absolute)")
install(TARGETS trispace_python LIBRARY DESTINATION ${TRISPACE_PYTHON_INSTALL_DIR}/trispace)
install(FILES ${PACKAGE_FILES} DESTINATION ${TRISPACE_PYTHON_INSTALL_DIR}/trispace)

# pytest under ctest: the tests in tests/python, the examples and the tutorial of docs/python.md.
if(TRISPACE_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE NO_PYTEST OUTPUT_QUIET ERROR_QUIET)
  if(NO_PYTEST)
    message(STATUS "trispace: pytest not found for ${Python_EXECUTABLE}, skipping the Python tests (Debian: python3-pytest)")
  else()
    # One ctest entry per test file, so ctest -j runs them side by side.
    file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
    foreach(test ${PYTHON_TESTS})
      get_filename_component(name ${test} NAME_WE)
      add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
      set_tests_properties(python.${name} PROPERTIES TIMEOUT 1800 ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;MPLBACKEND=Agg")
    endforeach()
  endif()
endif()
