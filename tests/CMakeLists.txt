# One GoogleTest executable per area: tests/<area>/*.cpp -> test_<area>.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(mujoco QUIET)
find_package(ALGLIB QUIET)

file(GLOB TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${TEST_AREAS})
  # An adapter's tests only where the adapter is built (canopen: TRISPACE_WITH_CANOPEN).
  if(area STREQUAL "canopen" AND NOT TARGET trispace_canopen)
    continue()
  endif()
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area MATCHES "^(support|fixtures|fuzz|layers|consumer)$")
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(area_sources)
      set(target test_${area})
      add_executable(${target} ${area_sources})
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${target} PRIVATE trispace::trispace GTest::gtest GTest::gtest_main)
      # Paths come from the environment at run time (support/paths.hpp), not compiled in.
      target_compile_options(${target} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/support/paths.hpp)
      # The tests paced to the wall clock through a transport are run serially (below), not
      # discovered into the parallel set.
      set(filter "")
      if(area STREQUAL "online")
        set(filter TEST_FILTER "-TrialsRos.*")
      endif()
      gtest_discover_tests(${target} TEST_PREFIX "${area}." DISCOVERY_TIMEOUT 60 ${filter}
        PROPERTIES TIMEOUT 1800 ENVIRONMENT TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR})
    endif()
  endif()
endforeach()

# A Section IX session in real time through ROS against the virtual robot (test_trials_ros.cpp):
# serial like the other real-time runs. Beside the sanitized build's CPU-bound tests its robot
# fell 201 ms behind its own clock (limit 200 ms) and the session stopped (a CI rehearsal,
# 2026-12-21).
if(TARGET test_online)
  add_test(NAME online.TrialsRos.ShortSectionNineSessionThroughTheVirtualRobot
    COMMAND test_online --gtest_filter=TrialsRos.ShortSectionNineSessionThroughTheVirtualRobot)
  set_tests_properties(online.TrialsRos.ShortSectionNineSessionThroughTheVirtualRobot PROPERTIES
    RUN_SERIAL TRUE TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
    ENVIRONMENT TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR})
endif()

# The reader fuzz harnesses, replayed over their corpora (fuzz/CMakeLists.txt).
if(NOT TRISPACE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The CANopen adapter's unit tests (frames, CiA 402, the master against the simulated drives)
# link the adapter.
if(TARGET test_canopen)
  target_link_libraries(test_canopen PRIVATE trispace_canopen)
endif()

# The runner against the simulated drives in a process of their own, over the loopback CAN frame
# channel: a clean run and each injected fault (docs/canopen.md). Serial: paced to the wall clock.
if(TARGET trispace_canopen_drives)
  add_test(NAME canopen.process
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/canopen/test_canopen_process.py)
  set_tests_properties(canopen.process PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;TRISPACE_CANOPEN_DRIVES=$<TARGET_FILE:trispace_canopen_drives>;TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# Areas whose tests need an independent engine or solver.
if(TARGET test_mujoco)
  target_link_libraries(test_mujoco PRIVATE mujoco::mujoco)
endif()
if(TARGET test_qp AND TARGET trispace_quadprog)
  target_link_libraries(test_qp PRIVATE trispace_quadprog)
endif()
foreach(target test_qp test_workspace test_control)
  if(TARGET ${target})
    target_include_directories(${target} PRIVATE ${ALGLIB_INCLUDE_DIRS})
    target_link_libraries(${target} PRIVATE ${ALGLIB_LIB})
  endif()
endforeach()

# The online runner through ROS against the virtual robot (pytest; each test starts its own
# roscore on a free loopback port). Serial: the loops are paced to the wall clock.
find_program(TRISPACE_ROSCORE roscore)
if(TRISPACE_ROS_FOUND AND TRISPACE_ROSCORE)
  add_test(NAME ros.online
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros/test_ros_online.py)
  set_tests_properties(ros.online PROPERTIES RUN_SERIAL TRUE TIMEOUT 900
    ENVIRONMENT "TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # Faults injected through ROS (issue 24): one run per fault, about 5 s each.
  add_test(NAME ros.faults
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros/test_ros_faults.py)
  set_tests_properties(ros.faults PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "trispace: ROS tests skipped (ROS 1 or roscore not found)")
endif()

# The ROS 2 adapter over DDS (docs/ros2.md): the runner against the virtual robot, the fault suite
# (tests/ros/test_ros_faults.py with TRISPACE_TRANSPORT=ros2), and the wire test through a DDS
# program built from an IDL of its own (ros2/ros2_wire_types.idl). Each test picks a free
# ROS_DOMAIN_ID and keeps DDS on loopback (ros2/conftest: ros_common's ros2 environment).
if(TRISPACE_ROS2_FOUND)
  idlc_generate(TARGET ros2_wire_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/ros2/ros2_wire_types.idl
    DEFAULT_EXTENSIBILITY final)
  add_executable(ros2_wire_check ros2/ros2_wire_check.c)
  target_link_libraries(ros2_wire_check PRIVATE ros2_wire_types CycloneDDS::ddsc)
  idlc_generate(TARGET ros2_wire_wrong_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/ros2/ros2_wire_wrong.idl
    DEFAULT_EXTENSIBILITY final)
  add_executable(ros2_wire_check_wrong ros2/ros2_wire_check.c)
  target_compile_definitions(ros2_wire_check_wrong PRIVATE WIRE_WRONG_TYPES)
  target_link_libraries(ros2_wire_check_wrong PRIVATE ros2_wire_wrong_types CycloneDDS::ddsc)
  set(TRISPACE_ROS2_TEST_ENV "TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRISPACE_ROS2_WIRE=$<TARGET_FILE:ros2_wire_check>;TRISPACE_ROS2_WIRE_WRONG=$<TARGET_FILE:ros2_wire_check_wrong>;TRISPACE_TRANSPORT=ros2;PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME ros2.online
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros2/test_ros2_online.py)
  add_test(NAME ros2.wire
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros2/test_ros2_wire.py)
  add_test(NAME ros2.faults
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros/test_ros_faults.py)
  # An HCDR (the FASTKIT star, its bases driven): the joints estimated from are the lengths' tick's.
  add_test(NAME ros2.hcdr
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros2/test_ros2_hcdr.py)
  set_tests_properties(ros2.online ros2.wire ros2.faults ros2.hcdr PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "${TRISPACE_ROS2_TEST_ENV}")
else()
  message(STATUS "trispace: ROS 2 tests skipped (Cyclone DDS not found)")
endif()

# The paced loop's thread of the real CLI: under strace no system call but its sleep, and counted by
# a preloaded malloc no allocation (pytest; on the simulated robot, and through ROS below).
add_library(loop_alloc_preload MODULE support/loop_alloc_preload.cpp)
target_link_libraries(loop_alloc_preload PRIVATE ${CMAKE_DL_LIBS})
set(TRISPACE_LOOP_TEST_ENV "TRISPACE_CLI=$<TARGET_FILE:trispace_cli>;TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRISPACE_ALLOC_PRELOAD=$<TARGET_FILE:loop_alloc_preload>;PYTHONDONTWRITEBYTECODE=1")
add_test(NAME online.loop_thread_syscalls
  COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/online/test_loop_syscalls.py)
set_tests_properties(online.loop_thread_syscalls PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
  ENVIRONMENT "${TRISPACE_LOOP_TEST_ENV}")
if(TRISPACE_ROS2_FOUND)
  add_test(NAME ros2.loop_thread
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros/test_ros_loop_thread.py)
  set_tests_properties(ros2.loop_thread PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "${TRISPACE_LOOP_TEST_ENV};${TRISPACE_ROS2_TEST_ENV}")
endif()
if(TRISPACE_ROS_FOUND AND TRISPACE_ROSCORE)
  add_test(NAME ros.loop_thread
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros/test_ros_loop_thread.py)
  set_tests_properties(ros.loop_thread PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "${TRISPACE_LOOP_TEST_ENV}")
endif()
if(TARGET trispace_canopen_drives)
  add_test(NAME canopen.loop_thread
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/canopen/test_canopen_loop_thread.py)
  set_tests_properties(canopen.loop_thread PROPERTIES RUN_SERIAL TRUE TIMEOUT 600
    ENVIRONMENT "${TRISPACE_LOOP_TEST_ENV};TRISPACE_CANOPEN_DRIVES=$<TARGET_FILE:trispace_canopen_drives>")
endif()

# The UDP adapter (docs/udp.md; always built): the reference peers against it and the wire
# checked by an independent decoder, the loop's thread under strace and the allocation counter,
# the wire's faults through a shim, the virtual robot's faults, and the star under 1 % deadline
# misses (pytest, loopback ports chosen free). Serial: the loops are paced to the wall clock.
set(TRISPACE_UDP_TEST_ENV "${TRISPACE_LOOP_TEST_ENV};TRISPACE_UDP_PEER=$<TARGET_FILE:udp_peer>")
foreach(suite peers loop_thread shim faults online)
  add_test(NAME udp.${suite}
    COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/udp/test_udp_${suite}.py)
  set_tests_properties(udp.${suite} PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 ENVIRONMENT "${TRISPACE_UDP_TEST_ENV}")
endforeach()

# tools/generate_chain.py against the committed generated models, and scripts/plot_scaling.py
# (pytest, with PyYAML and matplotlib).
add_test(NAME tools.scaling_scripts
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tools)
set_tests_properties(tools.scaling_scripts PROPERTIES ENVIRONMENT TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR})

# The build itself. build.layers: every #include of the core, the CLI and the adapters against the
# layers table of docs/architecture.md; build.layers_check_can_fail: that check on small trees
# with one bad include each (pytest).
add_test(NAME build.layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME build.layers_check_can_fail
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/layers)
set_tests_properties(build.layers_check_can_fail PROPERTIES ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# build.consumer: `cmake --install` into a temporary prefix, then tests/consumer, a project of its
# own, through find_package(trispace) (consumer/run_consumer.cmake).
add_test(NAME build.consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(build.consumer PROPERTIES TIMEOUT 600)
