cmake_minimum_required(VERSION 3.10)
project(mbot_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  geometry_msgs
  nav_msgs
  rosbag
  roscpp
  sensor_msgs
  tf2
  tf2_msgs
  tf2_ros
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS diagnostic_updater geometry_msgs nav_msgs rosbag roscpp sensor_msgs tf2 tf2_msgs tf2_ros
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS (include/mbot_common/ except ros/). Built with its own include directory
# only, not catkin's; test/test_layering.py checks every package's core for ROS includes.
add_library(${PROJECT_NAME}_core
  src/format.cpp
  src/grid_geometry.cpp
  src/params.cpp
  src/pose2d.cpp
  src/pose_history.cpp
  src/tool_args.cpp
  src/tool_params.cpp
  src/yaml_params.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include PRIVATE ${YAML_CPP_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core ${YAML_CPP_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# ROS glue (include/mbot_common/ros/): message conversions, the tf helper, ROS parameters, the bag reader,
# the queue of scans waiting for their poses.
add_library(${PROJECT_NAME}_ros
  src/bag_reader.cpp
  src/msg_conversion.cpp
  src/ros_params.cpp
  src/scan_queue.cpp
  src/tf_lookup.cpp
)
target_include_directories(${PROJECT_NAME}_ros PUBLIC include)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/tf_relay DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests: no roscore, no catkin include directories.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_format.cpp
    test/test_pose2d.cpp
    test/test_grid_geometry.cpp
    test/test_params.cpp
    test/test_tool_args.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})
  # ROS glue tests (conversions and the tf helper on a local buffer: no roscore).
  catkin_add_gtest(test_${PROJECT_NAME}_ros test/test_bag_reader.cpp test/test_msg_conversion.cpp test/test_scan_queue.cpp
    test/test_tf_lookup.cpp)
  target_include_directories(test_${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_${PROJECT_NAME}_ros ${PROJECT_NAME}_ros gtest_main)
  target_compile_options(test_${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})
endif()
