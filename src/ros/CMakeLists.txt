# ros: ROS 1 nodes (Debian's roscpp, plain CMake through pkg-config; DEPENDENCIES.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROS1 REQUIRED IMPORTED_TARGET roscpp std_msgs geometry_msgs sensor_msgs
                  trajectory_msgs visualization_msgs)
# Debian's rosbag_storage.pc requires a pluginlib.pc that Debian's (ROS 2) pluginlib-dev does not
# ship, and its bag.h includes the ROS 2 pluginlib's headers from their own folders: name them.
find_library(ROSBAG_STORAGE rosbag_storage REQUIRED)
find_library(ROSLZ4 roslz4 REQUIRED)
find_library(CONSOLE_BRIDGE console_bridge REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem)

# ROS 1's message headers do not compile as C++20 (std::allocator<void>::rebind): the one file
# that includes them is a C++17 library of its own (ros_io.h).
add_library(cogil_ros_io STATIC ros_io.cpp)
set_target_properties(cogil_ros_io PROPERTIES CXX_STANDARD 17)
target_include_directories(cogil_ros_io SYSTEM PRIVATE /usr/include/pluginlib /usr/include/class_loader
                           /usr/include/rcpputils /usr/include/rcutils /usr/include/ament_index_cpp)
target_link_libraries(cogil_ros_io PRIVATE PkgConfig::ROS1 ${ROSBAG_STORAGE} ${ROSLZ4}
                      ${CONSOLE_BRIDGE} Boost::filesystem)

cogil_module(ros SOURCES nodes.cpp DEPS cogil::execution cogil::perception cogil_ros_io)

add_executable(cogil-ros main.cpp)
target_link_libraries(cogil-ros PRIVATE cogil::ros CLI11::CLI11)
set_target_properties(cogil-ros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# roslaunch finds a node's executable inside its package: the build folder is package "cogil".
configure_file(${PROJECT_SOURCE_DIR}/ros/package.xml ${PROJECT_BINARY_DIR}/package.xml COPYONLY)

cogil_test(ros_test SOURCES test/ros_test.cpp DEPS cogil::ros cogil::teaching)
add_dependencies(ros_test cogil-ros)
cogil_benchmark(ros_bench SOURCES bench/ros_bench.cpp DEPS cogil::ros)
if(TARGET ros_bench)
  add_dependencies(ros_bench cogil-ros)
endif()
