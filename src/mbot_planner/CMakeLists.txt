cmake_minimum_required(VERSION 3.10)
project(mbot_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  geometry_msgs
  mbot_common
  mbot_mapping
  mbot_msgs
  nav_msgs
  roscpp
  std_srvs
  tf2_ros
  visualization_msgs
)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-nav REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS diagnostic_updater geometry_msgs mbot_common mbot_mapping mbot_msgs nav_msgs roscpp std_srvs tf2_ros visualization_msgs
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS. Built with its own include directory and mbot_common_core's only.
add_library(${PROJECT_NAME}_core
  src/astar_planner.cpp
  src/obstacle_distance_grid.cpp
  src/pure_pursuit.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_link_libraries(${PROJECT_NAME}_core mbot_common_core)
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# ROS glue shared by the nodes, and the nodes: <node>_ros.cpp (glue) + <node>_node.cpp (main).
add_library(${PROJECT_NAME}_ros src/ros_glue.cpp)
target_include_directories(${PROJECT_NAME}_ros PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})
add_executable(planner_node src/planner_node.cpp src/planner_ros.cpp)
add_executable(motion_controller_node src/motion_controller_node.cpp src/motion_controller_ros.cpp)
foreach(t planner_node motion_controller_node)
  target_include_directories(${t} PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${t} ${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
  add_dependencies(${t} ${catkin_EXPORTED_TARGETS})
  target_compile_options(${t} PRIVATE ${OWN_WARNINGS})
endforeach()

# Batch planning CLI (no roscore): map files through mbot_mapping's core loaders.
add_executable(astar_cli src/astar_cli.cpp)
target_include_directories(astar_cli PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(astar_cli ${PROJECT_NAME}_core mbot_common_core ${catkin_LIBRARIES})
add_dependencies(astar_cli ${catkin_EXPORTED_TARGETS})
target_compile_options(astar_cli PRIVATE ${OWN_WARNINGS})

# Benchmark (not a test): ours vs MRPT PlannerSimple2D.
add_executable(bench_planner bench/bench_planner.cpp)
target_link_libraries(bench_planner ${PROJECT_NAME}_core mrpt::nav mrpt::maps)
add_dependencies(bench_planner ${catkin_EXPORTED_TARGETS})
target_compile_options(bench_planner PRIVATE ${OWN_WARNINGS})

catkin_install_python(PROGRAMS scripts/drive_path
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS astar_cli bench_planner ${PROJECT_NAME}_core ${PROJECT_NAME}_ros motion_controller_node planner_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(DIRECTORY config launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
install(PROGRAMS bench/run_bench.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core and config tests: no roscore, no catkin include directories.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_astar.cpp
    test/test_config.cpp
    test/test_cost_field.cpp
    test/test_distance_grid.cpp
    test/test_incremental_prepare.cpp
    test/test_pure_pursuit.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core mbot_common_core gtest_main)
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  # Following plans in the simulator needs mbot_bringup's sim.launch: maze_follow.test and
  # square_drive.test are mbot_bringup's rostests.
  catkin_install_python(PROGRAMS test/cancel_goal_check.py test/nodes_check.py test/planner_bag_check.py
                        DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/nodes.test)
  # cancel_goal (the rviz panel's button) on the same synthetic map.
  add_rostest(test/cancel_goal.test)
  # planner_node on the map mapping_node builds from the project's bags/maze_turns.bag.
  add_rostest(test/planner_bag.test)
  roslaunch_add_file_check(launch)
endif()
