cmake_minimum_required(VERSION 3.25)
project(trispace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRISPACE_BUILD_TESTS "Build the tests" ON)
option(TRISPACE_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer harnesses for the readers (clang; `make fuzz` configures its own build directory).
option(TRISPACE_FUZZ "Build the libFuzzer harnesses (tests/fuzz)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)

# The library: every area under src/ (qp, model, kinematics, dynamics, trajectory, control,
# sim, learning, io), one target.
file(GLOB_RECURSE TRISPACE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(trispace ${TRISPACE_SOURCES})
add_library(trispace::trispace ALIAS trispace)
target_include_directories(trispace PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(trispace
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp tinyxml2::tinyxml2)
target_compile_options(trispace PRIVATE -Wall -Wextra -Wpedantic)

add_subdirectory(apps/trispace)

if(TRISPACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRISPACE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TRISPACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
