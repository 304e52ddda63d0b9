# The ROS 1 adapter (docs/ros.md): the Robot seam over topics, and the virtual robot. Built only
# when Debian's ROS 1 development packages are found; the core library never includes it.
add_library(trispace_ros src/ros_robot.cpp src/virtual_robot.cpp)
add_library(trispace::ros ALIAS trispace_ros)
target_include_directories(trispace_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(trispace_ros SYSTEM PRIVATE ${roscpp_INCLUDE_DIRS} ${TRISPACE_ROS_MSG_INCLUDE}
  ${TRISPACE_ROS_VIS_INCLUDE} ${TRISPACE_ROS_TF_INCLUDE})
target_link_libraries(trispace_ros PUBLIC trispace::trispace PRIVATE ${roscpp_LIBRARIES})
target_compile_options(trispace_ros PRIVATE -Wall -Wextra)
# ROS 1's generated message headers use std::allocator<void>::rebind, removed in C++20.
set_target_properties(trispace_ros PROPERTIES CXX_STANDARD 17)
