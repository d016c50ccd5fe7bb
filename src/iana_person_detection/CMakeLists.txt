cmake_minimum_required(VERSION 3.10)
project(iana_person_detection)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS nodes/person_data nodes/person_detection_node
  scripts/benchmark_gil.py scripts/benchmark_latency.py scripts/benchmark_mtcnn.py scripts/benchmark_recognition.py
  scripts/benchmark_speed.py scripts/lfw_embeddings.py scripts/benchmark_node_latency.py
  scripts/benchmark_hard_faces.py scripts/benchmark_face_band.py scripts/benchmark_node_rate.py
  scripts/benchmark_frame_path.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml")
  add_rostest(test/integration/person_events.test)
  add_rostest(test/integration/person_sim.test)
endif()
