cmake_minimum_required(VERSION 3.10)
project(mbot_msgs)

find_package(catkin REQUIRED COMPONENTS
  actionlib_msgs
  geometry_msgs
  message_generation
  nav_msgs
  std_msgs
)

add_message_files(FILES
  AprilTagDetection.msg
  AprilTagDetectionArray.msg
  Cone.msg
  ConeArray.msg
  DriveResult.msg
  ExplorationStatus.msg
  FollowStatus.msg
  ForkliftState.msg
  LiftEncoder.msg
  LocalizationStatus.msg
  Pallet.msg
  PalletArray.msg
  PlanStatus.msg
  WheelPwm.msg
  WheelState.msg
)
add_service_files(FILES PlanPath.srv ResetOdometry.srv SetSlamMode.srv)
add_action_files(FILES Forklift.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs nav_msgs std_msgs)

catkin_package(CATKIN_DEPENDS actionlib_msgs geometry_msgs message_runtime nav_msgs std_msgs)
