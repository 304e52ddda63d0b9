# One GoogleTest executable per area: tests/<area>/*.cpp -> test_<area>.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(mujoco QUIET)
find_package(ALGLIB QUIET)

file(GLOB TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${TEST_AREAS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "support" AND NOT area STREQUAL "fixtures"
     AND NOT area STREQUAL "fuzz")
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(area_sources)
      set(target test_${area})
      add_executable(${target} ${area_sources})
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${target} PRIVATE trispace::trispace GTest::gtest GTest::gtest_main)
      # Paths come from the environment at run time (support/paths.hpp), not compiled in.
      target_compile_options(${target} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/support/paths.hpp)
      gtest_discover_tests(${target} TEST_PREFIX "${area}." DISCOVERY_TIMEOUT 60
        PROPERTIES TIMEOUT 1800 ENVIRONMENT TRISPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR})
    endif()
  endif()
endforeach()

# The reader fuzz harnesses, replayed over their corpora (fuzz/CMakeLists.txt).
if(NOT TRISPACE_FUZZ)
  add_subdirectory(fuzz)
endif()

# Areas whose tests need an independent engine or solver.
if(TARGET test_mujoco)
  target_link_libraries(test_mujoco PRIVATE mujoco::mujoco)
endif()
if(TARGET test_qp)
  target_include_directories(test_qp PRIVATE ${ALGLIB_INCLUDE_DIRS})
  target_link_libraries(test_qp PRIVATE ${ALGLIB_LIB})
endif()
