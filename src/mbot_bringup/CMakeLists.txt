cmake_minimum_required(VERSION 3.10)
project(mbot_bringup)

# The exploration launch files start mbot_localization's, mbot_planner's and mbot_explore's
# nodes, but those packages (and mbot_mapping) depend on mbot_bringup for their tests and
# launch files: declaring the reverse exec_depend makes a cycle that catkin refuses. The launch
# files are checked by test/test_launch_files.py instead.
#catkin_lint: ignore launch_depend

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
install(DIRECTORY config launch rviz urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  roslaunch_add_file_check(launch/description.launch)
  roslaunch_add_file_check(launch/sim.launch)
  roslaunch_add_file_check(launch/robot.launch)
  roslaunch_add_file_check(launch/square.launch)
  # explore_stack.launch, explore_sim.launch and explore.launch start mbot_localization,
  # mbot_planner and mbot_explore nodes, which roslaunch-check wants declared in package.xml; but
  # mbot_mapping exec_depends and mbot_planner / mbot_explore test_depend on mbot_bringup, so
  # declaring them is a dependency cycle. test/test_launch_files.py checks those three instead
  # (they load with every argument resolved; every node's package and executable exists).
  catkin_install_python(PROGRAMS
    test/ground_truth_localization_check.py
    test/square_result_check.py
    test/explore_sim_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/ground_truth_localization.test)
  add_rostest(test/square_gyrodometry.test)
  add_rostest(test/explore_sim.test)
endif()
