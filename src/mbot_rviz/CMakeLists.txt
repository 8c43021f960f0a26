cmake_minimum_required(VERSION 3.10)
project(mbot_rviz)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  actionlib
  actionlib_msgs
  diagnostic_msgs
  geometry_msgs
  mbot_msgs
  pluginlib
  roscpp
  rviz
  sensor_msgs
  std_msgs
  std_srvs
)
find_package(Qt5 COMPONENTS Widgets REQUIRED)
set(CMAKE_AUTOMOC ON)

catkin_python_setup()
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib actionlib_msgs diagnostic_msgs geometry_msgs mbot_msgs pluginlib roscpp rviz sensor_msgs std_msgs
                 std_srvs
)

set(OWN_WARNINGS -Wall -Wextra -Werror)

# Core library: no ROS, no Qt (the status texts and the call worker thread).
add_library(${PROJECT_NAME}_core
  src/call_worker.cpp
  src/status_text.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(${PROJECT_NAME}_core Threads::Threads)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${OWN_WARNINGS})

# The rviz plugin (plugin_description.xml: lib/libmbot_rviz): MBotPanel and its widget.
add_library(${PROJECT_NAME}
  src/mbot_panel.cpp
  src/mbot_panel.h
  src/mbot_panel_widget.cpp
  src/mbot_panel_widget.h
)
target_include_directories(${PROJECT_NAME} PRIVATE include)
target_include_directories(${PROJECT_NAME} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME} ${PROJECT_NAME}_core ${catkin_LIBRARIES} Qt5::Widgets)
add_dependencies(${PROJECT_NAME} ${catkin_EXPORTED_TARGETS})
target_compile_options(${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(FILES plugin_description.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # Core tests: no roscore.
  catkin_add_gtest(test_${PROJECT_NAME}
    test/test_call_worker.cpp
    test/test_status_text.cpp
  )
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core gtest_main)
  target_compile_options(test_${PROJECT_NAME} PRIVATE ${OWN_WARNINGS})

  find_package(rostest REQUIRED)
  # The panel widget without rviz (offscreen Qt) against fake nodes: labels, calls, the GUI thread.
  add_rostest_gtest(test_panel_widgets test/panel_widgets.test test/test_panel_widgets.cpp)
  target_include_directories(test_panel_widgets PRIVATE include src)
  target_include_directories(test_panel_widgets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_panel_widgets ${PROJECT_NAME} ${catkin_LIBRARIES} Qt5::Widgets)
  add_dependencies(test_panel_widgets ${catkin_EXPORTED_TARGETS})
  target_compile_options(test_panel_widgets PRIVATE ${OWN_WARNINGS})
  catkin_install_python(PROGRAMS test/fake_slam_node.py test/panel_rviz_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  # rviz under Xvfb with a shipped config (mbot_bringup/rviz): the plugin loads, the panel shows live values.
  add_rostest(test/panel_rviz.test)
endif()
