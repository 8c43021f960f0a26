cmake_minimum_required(VERSION 3.10)
project(mbot_firmware_bridge)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  geometry_msgs
  mbot_common
  mbot_msgs
  nav_msgs
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
  tf2
  tf2_ros
)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS diagnostic_updater geometry_msgs mbot_common mbot_msgs nav_msgs roscpp sensor_msgs std_msgs std_srvs tf2 tf2_ros
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS (built with its own include directory and mbot_common's core only).
add_library(${PROJECT_NAME}_core
  src/diff_drive_odometry.cpp
  src/firmware_conversions.cpp
  src/lift_channel.cpp
  src/serial_port.cpp
  src/serial_protocol.cpp
  src/wheel_calibration.cpp
  src/wheel_calibration_fit.cpp
  src/wheel_controller.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_link_libraries(${PROJECT_NAME}_core mbot_common_core)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# ROS glue shared by this package's nodes and the simulator (include/mbot_firmware_bridge/ros/):
# the wheel_state, lift_encoder, imu and odometry messages.
add_library(${PROJECT_NAME}_ros
  src/msg_conversion.cpp
)
target_include_directories(${PROJECT_NAME}_ros PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})

# Nodes: <node>_ros.cpp (glue, parameters through src/<node>_options.h) + <node>_node.cpp (main).
add_executable(odometry_node src/odometry_node.cpp src/odometry_ros.cpp)
add_executable(mbot_bridge_node src/bridge_node.cpp src/bridge_ros.cpp)
add_executable(calibrate_wheels src/calibrate_wheels_node.cpp src/calibrate_wheels_ros.cpp)
foreach(node odometry_node mbot_bridge_node calibrate_wheels)
  target_include_directories(${node} PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${node} ${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
  add_dependencies(${node} ${catkin_EXPORTED_TARGETS})
  target_compile_options(${node} PRIVATE ${OWN_WARNINGS})
endforeach()

# Benchmark (bench/run_bench.sh runs it; not a test).
add_executable(bench_core bench/bench_core.cpp)
target_link_libraries(bench_core ${PROJECT_NAME}_core)
target_compile_options(bench_core PRIVATE ${OWN_WARNINGS})

install(TARGETS bench_core calibrate_wheels mbot_bridge_node ${PROJECT_NAME}_core ${PROJECT_NAME}_ros odometry_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS bench/run_bench.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_diff_drive_odometry.cpp
    test/test_odometry_calibration.cpp
    test/test_firmware_conversions.cpp
    test/test_lift_channel.cpp
    test/test_serial_protocol.cpp
    test/test_wheel_calibration_fit.cpp
    test/test_wheel_controller.cpp
    test/test_config.cpp
  )
  # test_config.cpp: the nodes' parameter tables (src/*_options.h, no ROS) against the shipped
  # config files and the README.
  target_include_directories(test_${PROJECT_NAME} PRIVATE src)
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE PACKAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  catkin_install_python(PROGRAMS
    test/odometry_node_tester.py
    test/bad_params_tester.py
    test/bridge_tester.py
    test/calibration_tester.py
    test/square_bag_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/bad_params.test)
  add_rostest(test/odometry.test)
  add_rostest(test/bridge.test)
  add_rostest(test/bridge_host.test)
  add_rostest(test/bridge_lift.test)
  add_rostest(test/bridge_lift_refused.test)
  # odometry_node replaying the project's bags/square.bag against its ground truth.
  add_rostest(test/square_bag.test)
  # Runs calibrate_wheels against mbot_sim (which depends on this package, so it cannot be a
  # declared dependency); registered only when mbot_sim is part of the build.
  if(NOT CATKIN_WHITELIST_PACKAGES OR "mbot_sim" IN_LIST CATKIN_WHITELIST_PACKAGES)
    add_rostest(test/calibration_sim.test)
  endif()
endif()
