cmake_minimum_required(VERSION 3.10)
project(mbot_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  geometry_msgs
  mbot_common
  mbot_firmware_bridge
  mbot_msgs
  nav_msgs
  roscpp
  rosgraph_msgs
  roslib
  sensor_msgs
  std_msgs
  visualization_msgs
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
# AprilTag 3.3 (Debian libapriltag-dev; no rosdep key): the simulated camera takes the true
# tag36h11 patterns from it, the tests detect the rendered tags with its detector.
pkg_check_modules(APRILTAG REQUIRED apriltag)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS diagnostic_updater geometry_msgs mbot_common mbot_firmware_bridge mbot_msgs nav_msgs roscpp rosgraph_msgs roslib sensor_msgs std_msgs visualization_msgs
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS. Built with its own include directory; it links only the ROS-free cores
# of mbot_firmware_bridge (wheel calibration, wheel controller) and mbot_common, never glue.
add_library(${PROJECT_NAME}_core
  src/camera_renderer.cpp
  src/diff_drive.cpp
  src/imu_model.cpp
  src/lidar_model.cpp
  src/lift_model.cpp
  src/maze_generator.cpp
  src/motor_model.cpp
  src/pallet.cpp
  src/scene.cpp
  src/simulator.cpp
  src/world.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include PRIVATE ${YAML_CPP_INCLUDE_DIRS} ${APRILTAG_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core mbot_firmware_bridge_core mbot_common_core ${YAML_CPP_LIBRARIES} ${APRILTAG_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# Node: ROS glue + main (parameters through src/sim_node_options.h; messages through
# mbot_firmware_bridge's and mbot_common's glue).
add_executable(${PROJECT_NAME}_node
  src/msg_conversion.cpp
  src/sim_node.cpp
  src/sim_ros.cpp
)
target_include_directories(${PROJECT_NAME}_node PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core mbot_firmware_bridge_ros mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_node ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_node PRIVATE ${OWN_WARNINGS})

# Offline tool (no roscore): one camera image of a world at a pose, as a PPM.
add_executable(render_camera tools/render_camera.cpp)
target_link_libraries(render_camera ${PROJECT_NAME}_core mbot_common_core)
target_compile_options(render_camera PRIVATE ${OWN_WARNINGS})

# Benchmark (not a test): simulated seconds per wall second, core only.
add_executable(bench_sim bench/bench_sim.cpp)
target_link_libraries(bench_sim ${PROJECT_NAME}_core)
target_compile_options(bench_sim PRIVATE ${OWN_WARNINGS})

install(TARGETS bench_sim ${PROJECT_NAME}_core ${PROJECT_NAME}_node render_camera
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS bench/camera_rtf.sh bench/run_bench.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)

  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_camera.cpp
    test/test_world.cpp
    test/test_maze.cpp
    test/test_models.cpp
    test/test_simulator.cpp
    test/test_config.cpp
    test/test_forklift.cpp
  )
  # test_config.cpp: the node's parameter table (src/sim_node_options.h, no ROS) against
  # config/sim.yaml and the README.
  # test_camera.cpp: the rendered tags through libapriltag's detector.
  target_include_directories(test_${PROJECT_NAME} PRIVATE src ${APRILTAG_INCLUDE_DIRS})
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core ${APRILTAG_LIBRARIES} gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE
    MBOT_SIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    PACKAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_install_python(PROGRAMS test/camera_check.py test/config_check.py test/maze_world_check.py test/sim_drive_tester.py
    test/sim_forklift_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/sim_camera.test)
  add_rostest(test/sim_forklift.test)
  add_rostest(test/sim_drive.test)
  add_rostest(test/sim_configs.test)
  add_rostest(test/sim_maze.test)
  roslaunch_add_file_check(launch)
endif()
