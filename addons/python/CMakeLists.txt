# The Python module `grl` (pybind11 + numpy; Debian: pybind11-dev python3-dev python3-numpy).
#
# Build tree: PYTHONPATH=<build>/python python3 -c "import grl"
# Installed:  cmake --install <build> [--prefix P] puts grl*.so in P/lib/python3.X/dist-packages
#             (GRL_PYTHON_INSTALL_DIR) and libgrl.so in P/lib; the module finds it by RPATH.
option(GRL_WITH_PYTHON "Build the Python module when pybind11 and numpy are found" ON)
if(NOT GRL_WITH_PYTHON)
  message(STATUS "GRL add-on python: disabled (GRL_WITH_PYTHON=OFF)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS python)
  return()
endif()

# Prefer the system interpreter, whose headers and numpy the Debian packages provide, over a
# python3 that happens to come first on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(STATUS "GRL add-on python: disabled (Python development files not found; install python3-dev)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS python)
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "GRL add-on python: disabled (pybind11 not found; install pybind11-dev)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS python)
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE GRL_NUMPY_MISSING
                OUTPUT_QUIET ERROR_QUIET)
if(GRL_NUMPY_MISSING)
  message(STATUS "GRL add-on python: disabled (numpy is not importable by ${Python_EXECUTABLE}; install python3-numpy)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS python)
  return()
endif()
message(STATUS "GRL add-on python: enabled (${Python_EXECUTABLE}, Python ${Python_VERSION}, pybind11 ${pybind11_VERSION})")

pybind11_add_module(grl_python MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/grl_python.cpp)
target_link_libraries(grl_python PRIVATE grl)
set(GRL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
include(GNUInstallDirs)
set(GRL_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the grl Python module (relative to the prefix)")
set_target_properties(grl_python PROPERTIES
  OUTPUT_NAME grl
  LIBRARY_OUTPUT_DIRECTORY ${GRL_PYTHON_DIR}
  INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..;$ORIGIN")
install(TARGETS grl_python LIBRARY DESTINATION ${GRL_PYTHON_INSTALL_DIR} COMPONENT python)
# The module needs the library; install it with the same component so that
# `cmake --install <build> --component python` is complete on its own.
install(TARGETS grl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT python)

if(GRL_BUILD_TESTS)
  enable_testing()
  set(GRL_PY_TESTS ${CMAKE_SOURCE_DIR}/tests/addons/python)
  # The C++ side of the "same steps" test.
  add_executable(grl_env_trace ${GRL_PY_TESTS}/env_trace.cpp)
  target_link_libraries(grl_env_trace PRIVATE grl)
  add_dependencies(grl_python grl_env_trace)
  add_test(NAME python.grl COMMAND ${Python_EXECUTABLE} -m unittest discover -v -s ${GRL_PY_TESTS} -p "test_*.py")
  set_tests_properties(python.grl PROPERTIES
    ENVIRONMENT "PYTHONPATH=${GRL_PYTHON_DIR};GRL_SOURCE_DIR=${CMAKE_SOURCE_DIR};GRL_BIN_DIR=${CMAKE_BINARY_DIR}/bin"
    TIMEOUT 300)
  # Installs the module and the library into a scratch prefix and imports it from there.
  add_test(NAME python.install
    COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/python-install-test
            -DPYTHON=${Python_EXECUTABLE} -DSITE=${GRL_PYTHON_INSTALL_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(python.install PROPERTIES TIMEOUT 120)
endif()
