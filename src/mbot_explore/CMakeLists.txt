cmake_minimum_required(VERSION 3.10)
project(mbot_explore)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  geometry_msgs
  mbot_common
  mbot_mapping
  mbot_msgs
  mbot_planner
  nav_msgs
  roscpp
  std_srvs
  tf2_ros
  visualization_msgs
)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS diagnostic_updater geometry_msgs mbot_common mbot_mapping mbot_msgs mbot_planner nav_msgs roscpp std_srvs tf2_ros
                 visualization_msgs
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS. Built with its own include directory and the cores it links only.
add_library(${PROJECT_NAME}_core
  src/coverage.cpp
  src/explorer.cpp
  src/frontier_finder.cpp
  src/frontier_goals.cpp
  src/staging.cpp
  src/target_selector.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_link_libraries(${PROJECT_NAME}_core mbot_planner_core mbot_common_core)
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# The node: ROS glue (explore_ros.cpp) + main (explore_node.cpp).
add_executable(explore_node src/explore_node.cpp src/explore_ros.cpp)
target_include_directories(explore_node PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(explore_node ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(explore_node ${catkin_EXPORTED_TARGETS})
target_compile_options(explore_node PRIVATE ${OWN_WARNINGS})

# Offline tool (no roscore): coverage of a saved map against the world (map_server YAML files).
add_executable(explore_eval tools/explore_eval.cpp)
target_include_directories(explore_eval PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(explore_eval ${PROJECT_NAME}_core mbot_mapping_core mbot_common_core)
add_dependencies(explore_eval ${catkin_EXPORTED_TARGETS})
target_compile_options(explore_eval PRIVATE ${OWN_WARNINGS})

# Benchmark (not a test): frontier update incremental vs full, one decision cycle.
add_executable(bench_explore bench/bench_explore.cpp)
target_link_libraries(bench_explore ${PROJECT_NAME}_core)
add_dependencies(bench_explore ${catkin_EXPORTED_TARGETS})
target_compile_options(bench_explore PRIVATE ${OWN_WARNINGS})

install(TARGETS bench_explore explore_eval explore_node ${PROJECT_NAME}_core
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
catkin_install_python(PROGRAMS bench/explore_mazes.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests: no roscore, no catkin include directories.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_config.cpp
    test/test_coverage.cpp
    test/test_explorer.cpp
    test/test_frontiers.cpp
    test/test_staging.cpp
    test/test_target_selector.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core mbot_common_core gtest_main)
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  # The explorations in the simulator need mbot_bringup's sim.launch: they are mbot_bringup's
  # rostests (explore_maze*.test, explore_pocket.test, explore_boxed_start.test).
  catkin_install_python(PROGRAMS test/nodes_check.py test/pose_lost_check.py test/explore_bag_check.py
                        DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/nodes.test)
  add_rostest(test/pose_lost.test)
  # explore_node's frontiers on the project's bags/explore.bag replayed through mapping_node.
  add_rostest(test/explore_bag.test)
  roslaunch_add_file_check(launch)
endif()
