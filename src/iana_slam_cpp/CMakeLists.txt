cmake_minimum_required(VERSION 3.10)
project(iana_slam_cpp)

add_compile_options(-std=c++17 -O2 -Wall -Wextra)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs iana_msgs map_msgs nav_msgs rosbag roscpp sensor_msgs std_srvs tf2 tf2_msgs tf2_ros)
find_package(Eigen3 REQUIRED)
find_package(ZLIB REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES iana_slam_core
  CATKIN_DEPENDS geometry_msgs iana_msgs map_msgs nav_msgs rosbag roscpp sensor_msgs std_srvs tf2 tf2_msgs tf2_ros
  DEPENDS EIGEN3 ZLIB)

include_directories(include ${EIGEN3_INCLUDE_DIR} ${ZLIB_INCLUDE_DIRS})

# ROS-free core: no catkin include directories on purpose.
add_library(iana_slam_core STATIC
  src/io/carmen_log.cpp
  src/io/map_quality.cpp
  src/io/mines_log.cpp
  src/io/relation_metric.cpp
  src/slam/likelihood_field.cpp
  src/slam/localizer.cpp
  src/slam/map_io.cpp
  src/slam/occupancy_grid.cpp
  src/slam/pose_graph.cpp
  src/slam/range_scan.cpp
  src/slam/scan_matcher.cpp
  src/slam/slam_system.cpp)
find_package(Threads REQUIRED)
target_link_libraries(iana_slam_core ${ZLIB_LIBRARIES} Threads::Threads)

# The runner also reads rosbags, so it (not the core) links rosbag and tf2.
add_executable(slam_offline src/ros/msg_conversion.cpp src/tools/bag_scans.cpp src/tools/slam_offline_main.cpp)
target_include_directories(slam_offline PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(slam_offline iana_slam_core ${catkin_LIBRARIES})
add_dependencies(slam_offline ${catkin_EXPORTED_TARGETS})
add_executable(slam_eval src/tools/slam_eval_main.cpp)
target_link_libraries(slam_eval iana_slam_core)

# The ROS wrapper: the only code that includes ros/ros.h.
add_executable(slam_node src/ros/msg_conversion.cpp src/ros/slam_node.cpp)
target_include_directories(slam_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(slam_node iana_slam_core ${catkin_LIBRARIES})
add_dependencies(slam_node ${catkin_EXPORTED_TARGETS})

add_executable(map_saver_node src/ros/map_saver_node.cpp src/ros/msg_conversion.cpp)
target_include_directories(map_saver_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(map_saver_node iana_slam_core ${catkin_LIBRARIES})
add_dependencies(map_saver_node ${catkin_EXPORTED_TARGETS})

install(TARGETS iana_slam_core map_saver_node slam_eval slam_node slam_offline
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/render_map.py benchmark/tf_rate.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS benchmark/sim_map_quality.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(_t scan_matcher occupancy_grid map_io map_quality mines_log pose_graph robustness slam_system localizer carmen_log relation_metric)
    catkin_add_gtest(${_t}_test test/unit/${_t}_test.cpp)
    target_link_libraries(${_t}_test iana_slam_core ${ZLIB_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  endforeach()
  catkin_add_gtest(bag_scans_test test/unit/bag_scans_test.cpp src/tools/bag_scans.cpp src/ros/msg_conversion.cpp)
  target_include_directories(bag_scans_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(bag_scans_test iana_slam_core ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
endif()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/integration/slam_bag.test DEPENDENCIES slam_node)
  add_rostest(test/integration/slam_localization.test DEPENDENCIES slam_node)
  add_rostest(test/integration/slam_bad_input.test DEPENDENCIES slam_node)
  add_rostest(test/integration/slam_graph_nodes.test DEPENDENCIES slam_node)
endif()
