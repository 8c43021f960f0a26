cmake_minimum_required(VERSION 3.10)
project(mbot_localization)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-bayes REQUIRED)
find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs
  diagnostic_updater
  geometry_msgs
  mbot_common
  mbot_mapping
  mbot_msgs
  nav_msgs
  roscpp
  sensor_msgs
  std_srvs
  tf2_ros
  visualization_msgs
)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS diagnostic_msgs diagnostic_updater geometry_msgs mbot_common mbot_mapping mbot_msgs nav_msgs roscpp sensor_msgs std_srvs tf2_ros visualization_msgs
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS. Built with its own include directory, the cores it links (mbot_common's
# and mbot_mapping's, whose include directories come with their targets) and Eigen, not
# catkin's (mbot_common/test/test_layering.py checks the includes).
add_library(${PROJECT_NAME}_core
  src/action_model.cpp
  src/distance_field.cpp
  src/free_space_sampler.cpp
  src/global_matcher.cpp
  src/particle.cpp
  src/particle_filter.cpp
  src/pose_graph.cpp
  src/resampler.cpp
  src/scan_matcher.cpp
  src/sensor_model.cpp
  src/slam.cpp
  src/trajectory_eval.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
target_include_directories(${PROJECT_NAME}_core SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core mbot_common_core mbot_mapping_core)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# ROS glue shared by the nodes: scan input (time jumps, unusable scans, laser mountings) and the
# estimate's messages.
add_library(${PROJECT_NAME}_ros src/estimate_msgs.cpp src/scan_input.cpp)
target_include_directories(${PROJECT_NAME}_ros PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${OWN_WARNINGS})

# Nodes: <node>_ros.cpp (glue) + <node>_node.cpp (main).
add_executable(mcl_node src/mcl_node.cpp src/mcl_ros.cpp)
add_executable(slam_node src/slam_node.cpp src/slam_ros.cpp)
foreach(t mcl_node slam_node)
  target_include_directories(${t} PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${t} ${PROJECT_NAME}_ros ${PROJECT_NAME}_core mbot_mapping_ros mbot_common_ros ${catkin_LIBRARIES})
  add_dependencies(${t} ${catkin_EXPORTED_TARGETS})
  target_compile_options(${t} PRIVATE ${OWN_WARNINGS})
endforeach()

# Offline tools (no roscore): arguments and --params through mbot_common, bags through its reader.
add_library(${PROJECT_NAME}_plot tools/plot.cpp)
target_include_directories(${PROJECT_NAME}_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_plot ${OpenCV_LIBS})
target_compile_options(${PROJECT_NAME}_plot PRIVATE ${OWN_WARNINGS})
add_executable(mcl_offline tools/mcl_offline.cpp)
add_executable(eval_trajectory tools/eval_trajectory.cpp)
add_executable(eval_relations tools/eval_relations.cpp)
add_executable(slam_offline tools/slam_offline.cpp)
set(TOOLS eval_relations eval_trajectory mcl_offline slam_offline)
foreach(t ${TOOLS})
  target_include_directories(${t} PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${t} ${PROJECT_NAME}_plot ${PROJECT_NAME}_core mbot_common_ros ${catkin_LIBRARIES})
  add_dependencies(${t} ${catkin_EXPORTED_TARGETS})
  target_compile_options(${t} PRIVATE ${OWN_WARNINGS})
endforeach()

# Benchmark (not a test): ours vs MRPT's CMonteCarloLocalization2D.
add_executable(bench_mcl bench/bench_mcl.cpp)
target_include_directories(bench_mcl PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(bench_mcl ${PROJECT_NAME}_core mbot_common_ros mrpt::slam mrpt::maps mrpt::obs mrpt::bayes ${catkin_LIBRARIES})
add_dependencies(bench_mcl ${catkin_EXPORTED_TARGETS})
target_compile_options(bench_mcl PRIVATE ${OWN_WARNINGS})

install(TARGETS bench_mcl eval_relations eval_trajectory ${PROJECT_NAME}_core ${PROJECT_NAME}_plot ${PROJECT_NAME}_ros mcl_node mcl_offline slam_node slam_offline
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS bench/mcl_datasets.sh bench/run_bench.sh bench/slam_datasets.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests (and the config check through mbot_common's helpers): no roscore, no catkin
  # include directories.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_action_model.cpp
    test/test_config.cpp
    test/test_eval.cpp
    test/test_global.cpp
    test/test_sensor_model.cpp
    test/test_graph.cpp
    test/test_particles.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core mbot_common_core gtest_main)
  target_compile_definitions(test_${PROJECT_NAME} PRIVATE PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  catkin_install_python(PROGRAMS test/mcl_bad_input_test.py test/mcl_bag_check.py test/offline_tools_test.py test/slam_mode_check.py
    test/slam_bad_input_test.py test/tf_relay.py test/scan_mangler.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/offline_tools.test)
  add_rostest(test/mcl_known.test)
  add_rostest(test/mcl_global.test)
  add_rostest(test/mcl_global_start.test)
  add_rostest(test/mcl_kidnap.test)
  add_rostest(test/mcl_bad_input.test)
  add_rostest(test/slam_bad_input.test)
  add_rostest(test/slam_node.test)
  # set_slam_mode: full SLAM <-> localization_only on the same bag.
  add_rostest(test/slam_mode.test)
  add_rostest(test/slam_mixed_beams.test)
endif()
