# The MPI adapter: how one command spreads over ranks. Always built (the CLI uses its interface);
# over MPI when found, otherwise as a single process that says so when started by a launcher.
if(TRISPACE_MPI_FOUND)
  add_library(trispace_cluster STATIC cluster_mpi.cpp evaluation_sharing.cpp)
  target_link_libraries(trispace_cluster PUBLIC trispace::trispace PRIVATE MPI::MPI_CXX)
  target_compile_definitions(trispace_cluster PUBLIC TRISPACE_WITH_MPI)
else()
  add_library(trispace_cluster STATIC cluster_single.cpp evaluation_sharing.cpp)
  target_link_libraries(trispace_cluster PUBLIC trispace::trispace)
endif()
add_library(trispace::cluster ALIAS trispace_cluster)
target_include_directories(trispace_cluster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(trispace_cluster PRIVATE -Wall -Wextra)
