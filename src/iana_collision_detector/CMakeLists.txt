cmake_minimum_required(VERSION 3.10)
project(iana_collision_detector)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs std_msgs tf2 tf2_ros)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: the frontal-sector distance.
add_library(${PROJECT_NAME}_core src/frontal_sector/frontal_sector.cpp)

add_executable(collision_detector_node src/ros/collision_detector_node.cpp)
target_link_libraries(collision_detector_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})

add_executable(collision_detector_benchmark src/frontal_sector/frontal_sector_benchmark.cpp)
target_link_libraries(collision_detector_benchmark ${PROJECT_NAME}_core)

install(TARGETS collision_detector_benchmark collision_detector_node ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(frontal_sector_test src/frontal_sector/frontal_sector_test.cpp)
  target_link_libraries(frontal_sector_test ${PROJECT_NAME}_core)
  find_package(rostest REQUIRED)
  add_rostest(test/integration/collision_detector.test DEPENDENCIES collision_detector_node)
endif()
