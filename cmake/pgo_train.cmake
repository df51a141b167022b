# The training step of GRL_PGO (cmake/pgo.cmake), run with cmake -P at every build:
#   SOURCE_DIR      the source tree
#   PGO_DIR         build/<preset>/pgo: build/ (the instrumented build), raw/ (its counts),
#                   profile/ (the counts the optimised build reads), stamps/, objects.txt
#   CONFIGURE_ARGS  the instrumented build's cache arguments, separated by '|'
# It (re)builds the instrumented libgrl and grld; when either (or this script) is newer than the
# last training, it runs the training experiments below, copies each profile that changed into profile/ and
# touches its stamp, so that only the objects whose profiles changed are compiled again.
cmake_minimum_required(VERSION 3.25)

set(build ${PGO_DIR}/build)

# Touches the stamp of the object whose profile is `gcda` (the object's path with '/' as '#').
function(touch_stamp gcda)
  string(REGEX REPLACE "\\.gcda$" "" name "${gcda}")
  string(REPLACE "#" "/" name "${name}")
  get_filename_component(dir ${PGO_DIR}/stamps/${name} DIRECTORY)
  file(MAKE_DIRECTORY ${dir})
  file(TOUCH ${PGO_DIR}/stamps/${name}.stamp)
endfunction()
string(REPLACE "|" ";" CONFIGURE_ARGS "${CONFIGURE_ARGS}")
# Configured again whenever the arguments change (the main build's flags or add-on options).
set(args_file ${PGO_DIR}/configure-args.txt)
set(old_args "")
if(EXISTS ${args_file})
  file(READ ${args_file} old_args)
endif()
if(NOT EXISTS ${build}/CMakeCache.txt OR NOT old_args STREQUAL "${CONFIGURE_ARGS}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} ${CONFIGURE_ARGS}
                  OUTPUT_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    file(REMOVE ${build}/CMakeCache.txt ${args_file})
    message(FATAL_ERROR "GRL_PGO: configuring the instrumented build in ${build} failed")
  endif()
  file(WRITE ${args_file} "${CONFIGURE_ARGS}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} --target grld RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "GRL_PGO: building the instrumented libgrl in ${build} failed")
endif()

# Training: every sample configuration of an online_learning experiment, each for about the same
# time (0.05-0.3 s in a release build), and the reference experiment and the random pendulum
# for longer. Blocks that the training never runs are compiled for size, so a configuration
# whose paths are not trained can get slower than without GRL_PGO: pendulum/qi_rbf.yaml took 20%
# longer when only the first two runs below trained (docs/performance.md, eleventh round). Fixed
# seeds: the same sources give the same profiles, so an unchanged object keeps its profile and
# is not compiled again. A run that fails only warns (an add-on may be missing), except the
# reference experiment's.
set(runs
    "pendulum/sarsa_tc.yaml|experiment/trials=2000"
    "pendulum/random.yaml|experiment/trials=2000"
    "pendulum/sarsa_tc.yaml|experiment/trials=200|experiment/agent/predictor/trace/type=trace/enumerated/accumulating"
    "pendulum/sarsa_tc.yaml|experiment/trials=200|experiment/agent/policy/projector/safe=1"
    "pendulum/sarsa_tc.yaml|experiment/trials=200|experiment/agent/policy/projector/safe=2"
    "pendulum/sarsa_tc.yaml|experiment/trials=200|experiment/agent/policy/projector/memory=65536"
    "acrobot/ilqg.yaml|experiment/trials=5"
    "acrobot/lqr.yaml|experiment/trials=300"
    "acrobot/sarsa_balancing.yaml|experiment/trials=300"
    "cart_double_pole/ac_tc.yaml|experiment/trials=300"
    "cart_double_pole/lqr.yaml|experiment/trials=100"
    "cart_double_pole/sarsa.yaml|experiment/trials=300"
    "cart_double_pole/sarsa_swingup.yaml|experiment/trials=100"
    "cart_pole/cma_ann.yaml|experiment/trials=300"
    "cart_pole/lqr.yaml|experiment/trials=100"
    "cart_pole/pid.yaml|experiment/trials=100"
    "cart_pole/sarsa.yaml|experiment/trials=300"
    "cart_pole/sarsa_balancing.yaml|experiment/trials=300"
    "compass_walker/sarsa_vref.yaml|experiment/trials=300"
    "compass_walker/sarsa_vrefu.yaml|experiment/trials=300"
    "compass_walker/sarsa_walk.yaml|experiment/trials=20"
    "flyer2d/lqr.yaml|experiment/trials=300"
    "flyer2d/sarsa.yaml|experiment/trials=300"
    "lua/pendulum_swingup.yaml|experiment/trials=100"
    "mountain/sarsa.yaml|experiment/trials=20"
    "ode/cart_pole_sarsa_tc.yaml|experiment/trials=10"
    "ode/pendulum_random.yaml|experiment/trials=10"
    "ode/pendulum_sarsa_tc.yaml|experiment/trials=10"
    "pendulum/ac_probability_tc.yaml|experiment/trials=300"
    "pendulum/ac_q_tc.yaml|experiment/trials=300"
    "pendulum/ac_qv_tc.yaml|experiment/trials=300"
    "pendulum/ac_tc.yaml|experiment/trials=300"
    "pendulum/advantage_tc.yaml|experiment/trials=300"
    "pendulum/dpg_tc.yaml|experiment/trials=300"
    "pendulum/dyna_llr.yaml|experiment/trials=10"
    "pendulum/expected_sarsa_tc.yaml|experiment/trials=300"
    "pendulum/ggq_tc.yaml|experiment/trials=300"
    "pendulum/ilqg.yaml|experiment/trials=5"
    "pendulum/lqr.yaml|experiment/trials=300"
    "pendulum/mcts.yaml|experiment/trials=1"
    "pendulum/multi_tc.yaml|experiment/trials=300"
    "pendulum/qi_rbf.yaml|experiment/trials=10"
    "pendulum/qv_tc.yaml|experiment/trials=300"
    "pendulum/sarsa_tc_noisy.yaml|experiment/trials=300"
    "pendulum/td_rbf.yaml|experiment/trials=300"
    "pendulum/uct.yaml|experiment/trials=1"
    "pinball/sarsa.yaml|experiment/trials=100"
    "pinball/sarsa_regulator.yaml|experiment/trials=50"
    "puddle/sarsa.yaml|experiment/trials=30"
    "swimmer/sarsa.yaml|experiment/trials=20"
    "tlm/sarsa.yaml|experiment/trials=100"
    "windy/sarsa.yaml|experiment/trials=300")

set(stamp ${PGO_DIR}/trained.stamp)
set(lib ${build}/lib/libgrl.so)
set(grld ${build}/bin/grld)
set(train TRUE)
if(EXISTS ${stamp} AND NOT ${lib} IS_NEWER_THAN ${stamp} AND NOT ${grld} IS_NEWER_THAN ${stamp}
   AND NOT ${CMAKE_CURRENT_LIST_FILE} IS_NEWER_THAN ${stamp})
  set(train FALSE)
endif()

# Some counters record addresses (the alignment of copied blocks), so the training runs without
# address-space randomisation where the system allows it: otherwise every training would change
# most profiles, and every build would compile most of the library again.
set(launcher "")
find_program(SETARCH setarch)
if(SETARCH)
  execute_process(COMMAND ${SETARCH} -R true RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(launcher ${SETARCH} -R)
  endif()
endif()

if(train)
  file(REMOVE_RECURSE ${PGO_DIR}/raw)
  file(MAKE_DIRECTORY ${PGO_DIR}/raw)
  foreach(run IN LISTS runs)
    string(REPLACE "|" ";" args "${run}")
    list(POP_FRONT args file)
    if(NOT EXISTS ${SOURCE_DIR}/cfg/${file})
      message(FATAL_ERROR "GRL_PGO: training configuration cfg/${file} not found")
    endif()
    execute_process(COMMAND ${launcher} ${grld} -q -s 1 ${SOURCE_DIR}/cfg/${file} ${args} experiment/output=
                    WORKING_DIRECTORY ${PGO_DIR} OUTPUT_QUIET RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      if(file STREQUAL "pendulum/sarsa_tc.yaml")
        message(FATAL_ERROR "GRL_PGO: training run 'grld cfg/${file} ${args}' failed (${rc})")
      endif()
      message(WARNING "GRL_PGO: training run 'grld cfg/${file} ${args}' failed (${rc}); its paths are not trained")
    endif()
  endforeach()
  file(GLOB made RELATIVE ${PGO_DIR}/raw ${PGO_DIR}/raw/*.gcda)
  file(MAKE_DIRECTORY ${PGO_DIR}/profile ${PGO_DIR}/stamps)
  foreach(gcda IN LISTS made)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${PGO_DIR}/raw/${gcda}
                            ${PGO_DIR}/profile/${gcda} RESULT_VARIABLE differ OUTPUT_QUIET ERROR_QUIET)
    if(NOT differ EQUAL 0)
      file(COPY_FILE ${PGO_DIR}/raw/${gcda} ${PGO_DIR}/profile/${gcda})
      touch_stamp(${gcda})
    endif()
  endforeach()
  # A profile the training no longer writes (its object left the library) would not match a
  # later compilation of that source: drop it, so that the source compiles without one.
  file(GLOB kept RELATIVE ${PGO_DIR}/profile ${PGO_DIR}/profile/*.gcda)
  foreach(gcda IN LISTS kept)
    if(NOT EXISTS ${PGO_DIR}/raw/${gcda})
      file(REMOVE ${PGO_DIR}/profile/${gcda})
      touch_stamp(${gcda})
    endif()
  endforeach()
  file(TOUCH ${stamp})
endif()

# Objects without a profile (never loaded by the training) still need a stamp to depend on.
file(STRINGS ${PGO_DIR}/objects.txt names)
foreach(name IN LISTS names)
  if(NOT EXISTS ${PGO_DIR}/stamps/${name}.stamp)
    string(REPLACE "/" "#" gcda "${name}.gcda")
    touch_stamp(${gcda})
  endif()
endforeach()
