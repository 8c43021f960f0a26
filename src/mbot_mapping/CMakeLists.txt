cmake_minimum_required(VERSION 3.10)
project(mbot_mapping)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs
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
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS geometry_msgs nav_msgs rosbag roscpp sensor_msgs std_srvs tf2 tf2_msgs tf2_ros
  DEPENDS YAML_CPP
)

include_directories(include ${catkin_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS})

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS.
add_library(${PROJECT_NAME}_core
  src/occupancy_grid.cpp
  src/ray_traversal.cpp
  src/pose.cpp
  src/scan_inserter.cpp
  src/map_compare.cpp
  src/map_io.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${YAML_CPP_LIBRARIES})
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_grid.cpp
    test/test_traversal.cpp
    test/test_insertion.cpp
    test/test_compare.cpp
    test/test_map_io.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE
    MBOT_MAPPING_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
