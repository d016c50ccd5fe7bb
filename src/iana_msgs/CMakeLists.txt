cmake_minimum_required(VERSION 3.10)
project(iana_msgs)

find_package(catkin REQUIRED COMPONENTS
  actionlib_msgs geometry_msgs message_generation sensor_msgs std_msgs)

file(GLOB _msg_files RELATIVE ${PROJECT_SOURCE_DIR}/msg ${PROJECT_SOURCE_DIR}/msg/*.msg)
file(GLOB _srv_files RELATIVE ${PROJECT_SOURCE_DIR}/srv ${PROJECT_SOURCE_DIR}/srv/*.srv)
file(GLOB _action_files RELATIVE ${PROJECT_SOURCE_DIR}/action ${PROJECT_SOURCE_DIR}/action/*.action)
add_message_files(FILES ${_msg_files})
add_service_files(FILES ${_srv_files})
add_action_files(FILES ${_action_files})
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs sensor_msgs std_msgs)

catkin_package(CATKIN_DEPENDS actionlib_msgs geometry_msgs message_runtime sensor_msgs std_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roscpp REQUIRED)
  # C++ echo node used by the round-trip rostest: it republishes every iana_msgs type it receives.
  include_directories(${roscpp_INCLUDE_DIRS} ${catkin_INCLUDE_DIRS})
  # The echo node handles every type of this package: the list is generated from msg/ and action/.
  set(_type_list "")
  set(_includes "")
  foreach(_f ${_msg_files})
    get_filename_component(_t ${_f} NAME_WE)
    string(APPEND _type_list "IANA_MSG(${_t})\n")
    string(APPEND _includes "#include <iana_msgs/${_t}.h>\n")
  endforeach()
  foreach(_f ${_action_files})
    get_filename_component(_a ${_f} NAME_WE)
    foreach(_suffix Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
      string(APPEND _type_list "IANA_MSG(${_a}${_suffix})\n")
      string(APPEND _includes "#include <iana_msgs/${_a}${_suffix}.h>\n")
    endforeach()
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_gen/iana_msgs_type_list.h "${_type_list}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_gen/iana_msgs_includes.h "${_includes}")
  add_executable(msg_echo_cpp EXCLUDE_FROM_ALL test/msg_echo_cpp.cpp)
  target_compile_definitions(msg_echo_cpp PRIVATE
    IANA_MSGS_INCLUDES="${CMAKE_CURRENT_BINARY_DIR}/test_gen/iana_msgs_includes.h"
    IANA_MSGS_TYPE_LIST="${CMAKE_CURRENT_BINARY_DIR}/test_gen/iana_msgs_type_list.h")
  target_link_libraries(msg_echo_cpp ${roscpp_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(msg_echo_cpp ${PROJECT_NAME}_generate_messages_cpp)
  add_dependencies(tests msg_echo_cpp)
  add_rostest(test/msg_roundtrip.test DEPENDENCIES msg_echo_cpp)
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml"
    DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
endif()
