# grlc, the configurator. The JSON API (catalogue, validation, YAML, runs) needs only the core
# library and is always built, so its unit tests run everywhere; the web server needs cpp-httplib
# (Debian: libcpp-httplib-dev) and builds only when it is found.
add_library(grlc_api STATIC api.cpp json.cpp)
target_include_directories(grlc_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grlc_api PUBLIC grl PRIVATE yaml-cpp)

# Debian builds cpp-httplib as a shared library (libcpp-httplib.so, pkg-config cpp-httplib).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(GRL_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
endif()
if(NOT GRL_HTTPLIB_FOUND)
  message(STATUS "GRL grlc: disabled (cpp-httplib not found; install libcpp-httplib-dev)")
  return()
endif()
message(STATUS "GRL grlc: enabled (cpp-httplib ${GRL_HTTPLIB_VERSION})")

set(GRLC_WEB ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/grlc.js
             ${CMAKE_CURRENT_SOURCE_DIR}/web/grlc.css)
set(GRLC_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
string(REPLACE ";" "\\;" GRLC_WEB_ARG "${GRLC_WEB}")
add_custom_command(OUTPUT ${GRLC_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GRLC_ASSETS} "-DFILES=${GRLC_WEB_ARG}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${GRLC_WEB} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the grlc web page")
add_executable(grlc main.cpp ${GRLC_ASSETS})
target_include_directories(grlc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grlc PRIVATE grlc_api PkgConfig::GRL_HTTPLIB CLI11::CLI11 Threads::Threads)

# End-to-end test in headless Chromium (tests/apps/grlc_browser_test.py): builds the pendulum
# SARSA configuration by clicking and typing, saves, runs and compares it. Skipped (exit code 77)
# without chromium and chromedriver.
if(GRL_BUILD_TESTS)
  enable_testing()
  # The system interpreter (the test needs only its standard library).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    add_test(NAME grlc_browser
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/apps/grlc_browser_test.py
              --grlc $<TARGET_FILE:grlc> --grld $<TARGET_FILE:grld> --source ${CMAKE_SOURCE_DIR}
              --artifacts ${CMAKE_BINARY_DIR}/test-artifacts/grlc_browser)
    set_tests_properties(grlc_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                         LABELS "browser;e2e")
  endif()
endif()
