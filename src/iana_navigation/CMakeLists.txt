cmake_minimum_required(VERSION 3.10)
project(iana_navigation)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS nodes/iana_navigation_node DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS benchmark/explore_benchmark.py benchmark/plot_exploration.py benchmark/coverage_misses.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS benchmark/explore_benchmark.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Driver arbiter (one driver at a time) and result mapping, no roscore.
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml")
  # Frontier exploration of the thesis test room: simulator + IANA SLAM + move_base, coverage >= 90 %.
  find_package(rostest REQUIRED)
  add_rostest(test/integration/explore_test_room.test)
  # Actions against fake drivers: preemption, cancel, success vs failure, final pose, one driver at a time.
  add_rostest(test/integration/navigation_actions.test)
endif()
