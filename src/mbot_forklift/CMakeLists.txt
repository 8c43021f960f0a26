cmake_minimum_required(VERSION 3.10)
project(mbot_forklift)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  actionlib
  diagnostic_updater
  geometry_msgs
  mbot_common
  mbot_msgs
  nav_msgs
  roscpp
  std_msgs
  std_srvs
  tf2
  tf2_geometry_msgs
  tf2_ros
  visualization_msgs
)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib diagnostic_updater geometry_msgs mbot_common mbot_msgs nav_msgs roscpp std_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros
                 visualization_msgs
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS. Built with its own include directory and mbot_common_core's only.
add_library(${PROJECT_NAME}_core
  src/approach_controller.cpp
  src/lift_controller.cpp
  src/pick_place.cpp
  src/trapezoid_profile.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_link_libraries(${PROJECT_NAME}_core mbot_common_core)
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

add_executable(forklift_node src/forklift_node.cpp src/forklift_ros.cpp)
target_include_directories(forklift_node PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(forklift_node ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(forklift_node ${catkin_EXPORTED_TARGETS})
target_compile_options(forklift_node PRIVATE ${OWN_WARNINGS})

install(TARGETS forklift_node ${PROJECT_NAME}_core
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
catkin_install_python(PROGRAMS bench/bench_pick_place.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests: no roscore. (mbot_common's headers come through the core's link to
  # mbot_common_core; catkin's include directories only as SYSTEM, for catkin_lint.)
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_approach_controller.cpp
    test/test_config.cpp
    test/test_lift_controller.cpp
    test/test_params.cpp
    test/test_pick_place.cpp
    test/test_trapezoid_profile.cpp
  )
  target_include_directories(test_${PROJECT_NAME} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core mbot_common_core gtest_main)
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

  # The node on a scripted lift link (no simulator). The pick / place runs in the simulator are
  # mbot_bringup's rostests (forklift_*.test): they need its sim.launch.
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  catkin_install_python(PROGRAMS test/forklift_link_check.py test/lift_plant.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/forklift_link.test)
  add_rostest(test/forklift_link_refused.test)
  roslaunch_add_file_check(launch)
endif()
