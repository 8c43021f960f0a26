cmake_minimum_required(VERSION 3.10)
project(mbot_firmware_bridge)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs
  mbot_msgs
  nav_msgs
  roscpp
  sensor_msgs
  std_srvs
  tf2
  tf2_ros
)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS geometry_msgs mbot_msgs nav_msgs roscpp sensor_msgs std_srvs tf2 tf2_ros
)

include_directories(include ${catkin_INCLUDE_DIRS})

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS.
add_library(${PROJECT_NAME}_core
  src/diff_drive_odometry.cpp
  src/firmware_conversions.cpp
  src/serial_port.cpp
  src/serial_protocol.cpp
  src/wheel_calibration.cpp
  src/wheel_calibration_fit.cpp
  src/wheel_controller.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# ROS glue shared by this package's nodes and the simulator.
add_library(${PROJECT_NAME}_ros
  src/ros_params.cpp
)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})

add_executable(odometry_node src/odometry_node.cpp src/odometry_ros.cpp)
target_link_libraries(odometry_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(odometry_node ${catkin_EXPORTED_TARGETS})
target_compile_options(odometry_node PRIVATE ${OWN_WARNINGS})

add_executable(mbot_bridge_node src/bridge_node.cpp src/bridge_ros.cpp)
target_link_libraries(mbot_bridge_node ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(mbot_bridge_node ${catkin_EXPORTED_TARGETS})
target_compile_options(mbot_bridge_node PRIVATE ${OWN_WARNINGS})

add_executable(calibrate_wheels src/calibrate_wheels_node.cpp src/calibrate_wheels_ros.cpp)
target_link_libraries(calibrate_wheels ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(calibrate_wheels ${catkin_EXPORTED_TARGETS})
target_compile_options(calibrate_wheels PRIVATE ${OWN_WARNINGS})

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
    test/test_firmware_conversions.cpp
    test/test_serial_protocol.cpp
    test/test_wheel_calibration_fit.cpp
    test/test_wheel_controller.cpp
  )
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
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/bad_params.test)
  add_rostest(test/odometry.test)
  add_rostest(test/bridge.test)
  add_rostest(test/bridge_host.test)
  # Runs calibrate_wheels against mbot_sim (which depends on this package, so it cannot be a
  # declared dependency); registered only when mbot_sim is part of the build.
  if(NOT CATKIN_WHITELIST_PACKAGES OR "mbot_sim" IN_LIST CATKIN_WHITELIST_PACKAGES)
    add_rostest(test/calibration_sim.test)
  endif()
endif()
