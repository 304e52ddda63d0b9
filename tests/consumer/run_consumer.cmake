# ctest build.consumer: installs the trispace build into a fresh temporary prefix (the Development
# component: library, headers, package config), builds tests/consumer against it through
# find_package and CMAKE_PREFIX_PATH alone, and runs it on a shipped model.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DGENERATOR=... -DCXX=... -DCXX_FLAGS=...
#         -DLAUNCHER=...] -P run_consumer.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}= is required")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})  # nothing left from an earlier install can hide a missing file

execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Development
  OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
list(LENGTH installed count)
message(STATUS "run_consumer: installed ${count} files into ${prefix}")

set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${build} -DCMAKE_PREFIX_PATH=${prefix})
if(GENERATOR)
  list(APPEND configure -G ${GENERATOR})
endif()
if(CXX)
  list(APPEND configure -DCMAKE_CXX_COMPILER=${CXX})
endif()
if(CXX_FLAGS)  # a sanitized build's library needs the same runtime in the consumer
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${configure} COMMAND_ERROR_IS_FATAL ANY)
# The package must come from the fresh prefix, not from an installed trispace elsewhere.
file(STRINGS ${build}/CMakeCache.txt found REGEX "^trispace_DIR:")
if(NOT found MATCHES "^trispace_DIR:PATH=${prefix}/lib[^/]*/cmake/trispace$")
  message(FATAL_ERROR "run_consumer: trispace was found at '${found}', not in ${prefix}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${build}/consumer ${SOURCE_DIR}/models/bmarm.yaml COMMAND_ERROR_IS_FATAL ANY)
