cmake_minimum_required(VERSION 3.10)
project(mbot_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs
  mbot_mapping
  nav_msgs
  roscpp
  std_msgs
  tf2
  tf2_geometry_msgs
  tf2_ros
)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-nav REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS geometry_msgs mbot_mapping nav_msgs roscpp std_msgs tf2 tf2_geometry_msgs tf2_ros
)

include_directories(include ${catkin_INCLUDE_DIRS})

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS.
add_library(${PROJECT_NAME}_core
  src/obstacle_distance_grid.cpp
  src/astar_planner.cpp
  src/pure_pursuit.cpp
)
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# Batch planning CLI (no roscore): map files through mbot_mapping's core loaders.
add_executable(astar_cli src/astar_cli.cpp)
target_link_libraries(astar_cli ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(astar_cli ${catkin_EXPORTED_TARGETS})
target_compile_options(astar_cli PRIVATE ${OWN_WARNINGS})

# Benchmark (not a test): ours vs MRPT PlannerSimple2D.
add_executable(bench_planner bench/bench_planner.cpp)
target_link_libraries(bench_planner ${PROJECT_NAME}_core mrpt::nav mrpt::maps)
add_dependencies(bench_planner ${catkin_EXPORTED_TARGETS})
target_compile_options(bench_planner PRIVATE ${OWN_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core astar_cli bench_planner
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(PROGRAMS bench/run_bench.sh DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/bench)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_distance_grid.cpp
    test/test_astar.cpp
    test/test_pure_pursuit.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})
endif()
