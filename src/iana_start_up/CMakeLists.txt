cmake_minimum_required(VERSION 3.10)
project(iana_start_up)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  # Unit tests of the startup composition, the lint state of the workspace and the test harness itself (no roscore).
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml")
endif()
