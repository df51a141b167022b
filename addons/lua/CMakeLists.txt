# task/lua: tasks written in Lua 5.4. Builds only when Lua 5.4 is found.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(GRL_LUA QUIET IMPORTED_TARGET lua5.4)
endif()
if(NOT GRL_LUA_FOUND)
  message(STATUS "GRL add-on lua: disabled (Lua 5.4 not found; install liblua5.4-dev)")
  return()
endif()
message(STATUS "GRL add-on lua: enabled (Lua ${GRL_LUA_VERSION})")
grl_addon_sources(${CMAKE_CURRENT_SOURCE_DIR}/lua_task.cpp)
target_link_libraries(grl PRIVATE PkgConfig::GRL_LUA)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/lua_task.cpp TARGET_DIRECTORY grl APPEND PROPERTY
  COMPILE_DEFINITIONS GRL_LUA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
