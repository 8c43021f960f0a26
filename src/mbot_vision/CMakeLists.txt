cmake_minimum_required(VERSION 3.10)
project(mbot_vision)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS
  scripts/camera_node
  scripts/cone_detector_node
  scripts/detect_cones
  scripts/detect_tags
  scripts/tag_detector_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_install_python(PROGRAMS
    test/bag_vision_check.py
    test/camera_node_check.py
    test/cone_detector_check.py
    test/tag_detector_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  )
  add_rostest(test/camera_node.test)
  add_rostest(test/camera_tour_bag.test)
  add_rostest(test/cone_detector.test)
  add_rostest(test/tag_detector.test)
endif()
