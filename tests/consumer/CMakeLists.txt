# A project outside trispace that uses an installed trispace, as a user's would:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=<trispace's install prefix>
# ctest's build.consumer installs the build into a temporary prefix and builds this against it
# (run_consumer.cmake).
cmake_minimum_required(VERSION 3.25)
project(trispace_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(trispace 0.1 CONFIG REQUIRED)
message(STATUS "consumer: trispace ${trispace_VERSION} from ${trispace_DIR}")
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE trispace::trispace)
