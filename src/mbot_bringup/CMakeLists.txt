cmake_minimum_required(VERSION 3.10)
project(mbot_bringup)

find_package(catkin REQUIRED COMPONENTS roslaunch)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS
  scripts/drive_square
  scripts/drive_waypoints
  scripts/exploration_report
  scripts/ground_truth_localization
  scripts/plot_exploration
  scripts/static_tf
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(PROGRAMS scripts/record_bag.sh
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch rviz urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # mbot_bringup is the top of the stack: it depends on every package whose nodes its launch
  # files start, and the rostests that need the whole simulator (sim.launch) live here.
  roslaunch_add_file_check(launch)
  catkin_install_python(PROGRAMS
    test/forklift_check.py
    test/ground_truth_localization_check.py
    test/square_result_check.py
    test/explore_sim_check.py
    test/explore_check.py
    test/maze_follow_check.py
    test/sim_vision_check.py
    test/square_drive_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/ground_truth_localization.test)
  add_rostest(test/square_gyrodometry.test)
  add_rostest(test/explore_sim.test)
  # mbot_planner's plans followed in the simulator (Pure Pursuit on ground truth).
  add_rostest(test/maze_follow.test)
  add_rostest(test/square_drive.test)
  # mbot_explore's explorations in the simulator (mapping_node, planner, explore_node).
  add_rostest(test/explore_maze.test)
  add_rostest(test/explore_maze_gen.test)
  add_rostest(test/explore_pocket.test)
  add_rostest(test/explore_boxed_start.test)
  # mbot_vision's detectors on the simulated camera.
  add_rostest(test/sim_vision.test)
  add_rostest(test/sim_vision_empty.test)
  # mbot_forklift's forklift_node on the simulator's lift and pallets.
  add_rostest(test/forklift_pick_place.test)
  add_rostest(test/forklift_approach.test)
  add_rostest(test/forklift_cancel.test)
  add_rostest(test/forklift_tag_lost.test)
  add_rostest(test/forklift_jammed_lift.test)
endif()
