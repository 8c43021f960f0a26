cmake_minimum_required(VERSION 3.10)
project(mbot_mapping)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  geometry_msgs
  mbot_common
  nav_msgs
  rosbag
  roscpp
  sensor_msgs
  std_srvs
  tf2
  tf2_msgs
  tf2_ros
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-ros1bridge REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS diagnostic_updater geometry_msgs mbot_common nav_msgs rosbag roscpp sensor_msgs std_srvs tf2 tf2_msgs tf2_ros
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS (include/mbot_mapping/ except ros/). Built with its own include
# directory, mbot_common's core and yaml-cpp only, not catkin's (mbot_common's
# test/test_layering.py checks the includes).
add_library(${PROJECT_NAME}_core
  src/map_compare.cpp
  src/map_io.cpp
  src/mapper.cpp
  src/miss_runs.cpp
  src/occupancy_grid.cpp
  src/ray_traversal.cpp
  src/scan_inserter.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_include_directories(${PROJECT_NAME}_core SYSTEM PRIVATE ${YAML_CPP_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core mbot_common_core ${YAML_CPP_LIBRARIES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# ROS glue shared by the nodes and the offline tools: OccupancyMap <-> nav_msgs/OccupancyGrid
# (include/mbot_mapping/ros/msg_conversion.h, installed) and the bag tools' adapter over
# mbot_common::readBag (src/bag_scans.h).
add_library(${PROJECT_NAME}_ros
  src/bag_scans.cpp
  src/msg_conversion.cpp
)
target_include_directories(${PROJECT_NAME}_ros PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})

# Nodes: <node>_ros.cpp (glue, parameters through src/<node>_options.h) + <node>_node.cpp (main).
add_executable(map_server src/map_server_node.cpp src/map_server_ros.cpp)
add_executable(map_saver src/map_saver_node.cpp src/map_saver_ros.cpp)
add_executable(mapping_node src/mapping_node.cpp src/mapping_ros.cpp)
# Offline tools (no roscore; options through the nodes' tables, src/tool_options.h).
add_executable(map_from_bag src/map_from_bag.cpp)
add_executable(compare_maps src/compare_maps.cpp)
add_executable(convert_map src/convert_map.cpp)
# MRPT cross-check tools (MRPT 2.5 + mrpt-ros1bridge).
add_library(${PROJECT_NAME}_mrpt src/mrpt_grid.cpp)
target_include_directories(${PROJECT_NAME}_mrpt PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_mrpt ${PROJECT_NAME}_ros ${PROJECT_NAME}_core mrpt::maps mrpt::obs mrpt::ros1bridge ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_mrpt ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_mrpt PRIVATE ${OWN_WARNINGS})
add_executable(mrpt_crosscheck src/mrpt_crosscheck.cpp)
target_link_libraries(mrpt_crosscheck ${PROJECT_NAME}_mrpt)
# Benchmark (not a test).
add_executable(bench_insertion bench/bench_insertion.cpp)
target_include_directories(bench_insertion PRIVATE src include ${catkin_INCLUDE_DIRS})
target_link_libraries(bench_insertion ${PROJECT_NAME}_mrpt)
add_dependencies(bench_insertion ${catkin_EXPORTED_TARGETS})
target_compile_options(bench_insertion PRIVATE ${OWN_WARNINGS})
add_executable(rawlog_to_bag src/rawlog_to_bag.cpp)
target_link_libraries(rawlog_to_bag ${PROJECT_NAME}_mrpt)
set(ROS_EXECUTABLES compare_maps convert_map map_from_bag map_saver map_server mapping_node mrpt_crosscheck rawlog_to_bag)
foreach(t ${ROS_EXECUTABLES})
  target_include_directories(${t} PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${t} ${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
  add_dependencies(${t} ${catkin_EXPORTED_TARGETS})
  target_compile_options(${t} PRIVATE ${OWN_WARNINGS})
endforeach()

install(TARGETS bench_insertion ${ROS_EXECUTABLES} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_mrpt ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS bench/run_bench.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  find_package(mbot_sim REQUIRED)

  # Test helper: the simulator's world as a map file (ground truth for the map tests).
  add_executable(export_sim_world test/export_sim_world.cpp)
  target_include_directories(export_sim_world PRIVATE include ${mbot_sim_INCLUDE_DIRS})
  target_link_libraries(export_sim_world ${PROJECT_NAME}_core ${mbot_sim_LIBRARIES})
  add_dependencies(export_sim_world ${catkin_EXPORTED_TARGETS})
  target_compile_options(export_sim_world PRIVATE ${OWN_WARNINGS})
  install(TARGETS export_sim_world RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  # Core tests (no ROS): test_config.cpp checks the nodes' parameter tables (src/*_options.h)
  # and the tools' options (src/tool_options.h) against the shipped config files and the README.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_compare.cpp
    test/test_config.cpp
    test/test_grid.cpp
    test/test_insertion.cpp
    test/test_map_io.cpp
    test/test_traversal.cpp
  )
  target_include_directories(test_${PROJECT_NAME} PRIVATE src)  # miss_runs.h, the option tables
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE PACKAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})
  # ROS glue tests (no roscore): the OccupancyGrid rules, the bag adapter on bags it writes.
  catkin_add_gtest(test_${PROJECT_NAME}_ros test/test_msg_conversion.cpp test/test_bag_scans.cpp)
  target_include_directories(test_${PROJECT_NAME}_ros PRIVATE src include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_${PROJECT_NAME}_ros ${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
  target_compile_options(test_${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})

  catkin_install_python(PROGRAMS
    test/config_test.py test/map_saver_test.py test/map_server_test.py test/mapping_test.py test/offline_tools_test.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/configs.test)
  add_rostest(test/map_server.test)
  add_rostest(test/map_saver.test)
  add_rostest(test/mapping_node.test)
  add_rostest(test/offline_tools.test)
  roslaunch_add_file_check(launch)
endif()
