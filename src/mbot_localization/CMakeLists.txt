cmake_minimum_required(VERSION 3.10)
project(mbot_localization)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs
  mbot_mapping
  nav_msgs
  rosbag
  roscpp
  sensor_msgs
  std_msgs
  std_srvs
  tf2
  tf2_msgs
  tf2_ros
)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS geometry_msgs mbot_mapping nav_msgs rosbag roscpp sensor_msgs std_msgs std_srvs tf2 tf2_msgs tf2_ros
)

include_directories(include ${catkin_INCLUDE_DIRS})

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS.
add_library(${PROJECT_NAME}_core
  src/action_model.cpp
  src/distance_field.cpp
  src/free_space_sampler.cpp
  src/particle.cpp
  src/particle_filter.cpp
  src/resampler.cpp
  src/sensor_model.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${mbot_mapping_LIBRARIES})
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
    test/test_action_model.cpp
    test/test_sensor_model.cpp
    test/test_particles.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})
endif()
