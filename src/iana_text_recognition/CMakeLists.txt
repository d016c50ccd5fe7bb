cmake_minimum_required(VERSION 3.10)
project(iana_text_recognition)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS nodes/text_recognition_node nodes/door_sign_mapper benchmark/sim_sign_tour_driver benchmark/full_exploration_driver
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  # ROS-free core: reader steps, real photos, generator, door-sign fusion and geometry (no roscore).
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml")
  add_rostest(test/integration/text_recognition.test)
  add_rostest(test/integration/door_sign_mapper.test)
  add_rostest(test/integration/door_sign_viewpoints.test)
  add_rostest(test/integration/door_sign_graph_nodes.test)
  add_rostest(test/integration/sim_door_sign.test)
endif()
