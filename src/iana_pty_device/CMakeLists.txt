cmake_minimum_required(VERSION 3.0.2)
project(iana_pty_device)

find_package(catkin REQUIRED)

catkin_python_setup()
catkin_package()

if(CATKIN_ENABLE_TESTING)
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml")
endif()
