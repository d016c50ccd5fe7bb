cmake_minimum_required(VERSION 3.10)
project(iana_move_base)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  actionlib geometry_msgs iana_msgs move_base_msgs nav_msgs roscpp sensor_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: costmap layers, global planner, DWA, recoveries.
add_library(${PROJECT_NAME}_core
  src/costmap/inflation.cpp
  src/costmap/layered_costmap.cpp
  src/planning/dwa_planner.cpp
  src/planning/global_planner.cpp
  src/planning/moving_obstacles.cpp
  src/recovery/recovery_sequence.cpp)

add_executable(move_base src/ros/costmap_ros.cpp src/ros/move_base_node.cpp src/ros/move_base_ros.cpp)
target_link_libraries(move_base ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(move_base ${catkin_EXPORTED_TARGETS})

add_executable(planner_benchmark src/planning/planner_benchmark.cpp)
target_link_libraries(planner_benchmark ${PROJECT_NAME}_core)

# Closed-loop reproductions of open problems, as measuring tools (they print figures, nothing passes or fails).
foreach(_b door_walker door_mouth)
  add_executable(${_b}_benchmark benchmark/${_b}_benchmark.cpp)
  target_link_libraries(${_b}_benchmark ${PROJECT_NAME}_core)
endforeach()

install(TARGETS door_mouth_benchmark door_walker_benchmark ${PROJECT_NAME}_core move_base planner_benchmark
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(_t inflation layered_costmap)
    catkin_add_gtest(${_t}_test src/costmap/${_t}_test.cpp test/gtest_main.cpp)
    target_link_libraries(${_t}_test ${PROJECT_NAME}_core)
  endforeach()
  foreach(_t global_planner dwa_planner moving_obstacles)
    catkin_add_gtest(${_t}_test src/planning/${_t}_test.cpp test/gtest_main.cpp)
    target_link_libraries(${_t}_test ${PROJECT_NAME}_core)
  endforeach()
  find_package(rostest REQUIRED)
  # Needs iana_sim and iana_description's robot_description.launch at run time (both test_depend).
  add_rostest(test/integration/thesis_navigation.test DEPENDENCIES move_base)
  add_rostest(test/integration/bad_input.test DEPENDENCIES move_base)
  catkin_add_gtest(recovery_sequence_test src/recovery/recovery_sequence_test.cpp test/gtest_main.cpp)
  target_link_libraries(recovery_sequence_test ${PROJECT_NAME}_core)
endif()
