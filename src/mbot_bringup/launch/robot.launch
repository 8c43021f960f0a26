<launch>
  <!-- On the MBot's Raspberry Pi: firmware bridge (serial to the Pico), lidar driver, camera,
       robot model, odometry, and the stack of one use (`mode`, stack.launch).
       roslaunch mbot_bringup robot.launch                       (teleop: drive it from the keyboard)
       roslaunch mbot_bringup robot.launch mode:=slam
       roslaunch mbot_bringup robot.launch mode:=navigation map:=$HOME/maps/maze.yaml

       Arguments:
         mode          teleop | slam | localization | navigation | explore | none (teleop); see stack.launch
         map           localization / navigation: a map_server .yaml or BotLab .map file (required there)
         initial_pose  localization / navigation: "x y theta" in the map frame, or "global" ("0 0 0")
         teleop        teleop_keyboard in this terminal (default: true in modes teleop, slam, localization)
         port          the Pico's serial port (/dev/mbot_lcm)
         control_mode  firmware: the firmware's wheel PID (VEL_CMD) | host: ours (firmware)
         calibration   the wheel calibration (mbot_firmware_bridge/config/calibration_robot.yaml); its
                       UMBmark keys (wheel_radius, track), when present, are odometry's too
         use_gyro      gyrodometry for `odom` (true)
         gyro_mode     threshold: the gyro's heading only where it disagrees with the encoders | always:
                       whenever the gyro is healthy (threshold); see mbot_firmware_bridge's odometry_node
         lidar         rplidar: rplidar_ros's rplidarNode when that package is installed or in the
                       workspace (else an error saying what to do) | none: start no lidar driver (rplidar)
         lidar_port    the lidar's serial port (/dev/rplidar)
         camera        opencv: mbot_vision's camera_node | none: another driver publishes
                       camera/image_raw + camera/camera_info (opencv)
         camera_device the V4L2 device or index for camera_node (/dev/video0)
         camera_calibration  camera_node's calibration YAML (mbot_vision/config/camera_calibration.yaml)
         vision        also tag_detector_node and cone_detector_node on the camera (false)
         rviz          rviz here with the mode's view (false; normally rviz runs on a laptop)
         explore_config  explore mode: explore_node's parameters (mbot_explore/config/explore_node.yaml) -->
  <arg name="mode" default="teleop"/>
  <arg name="map" default=""/>
  <arg name="initial_pose" default="0 0 0"/>
  <arg name="teleop" default="$(eval arg('mode') in ('teleop', 'slam', 'localization'))"/>
  <arg name="port" default="/dev/mbot_lcm"/>
  <arg name="control_mode" default="firmware"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_robot.yaml"/>
  <arg name="use_gyro" default="true"/>
  <arg name="gyro_mode" default="threshold"/>
  <arg name="lidar" default="rplidar"/>
  <arg name="lidar_port" default="/dev/rplidar"/>
  <arg name="camera" default="opencv"/>
  <arg name="camera_device" default="/dev/video0"/>
  <arg name="camera_calibration" default="$(find mbot_vision)/config/camera_calibration.yaml"/>
  <arg name="vision" default="false"/>
  <arg name="rviz" default="false"/>
  <arg name="explore_config" default="$(find mbot_explore)/config/explore_node.yaml"/>

  <!-- A map is required where the mode localizes on one. -->
  <arg name="_map_check" value="$(eval mode not in ('localization', 'navigation') or map.strip() != '' or
                                       arg('map_is_required_in_modes_localization_and_navigation'))"/>

  <!-- The bridge's firmware-odometry reset is renamed reset_firmware_odometry: the odometry
       node owns reset_odometry. -->
  <include file="$(find mbot_firmware_bridge)/launch/bridge.launch">
    <arg name="port" value="$(arg port)"/>
    <arg name="control_mode" value="$(arg control_mode)"/>
    <arg name="calibration" value="$(arg calibration)"/>
  </include>
  <include file="$(find mbot_bringup)/launch/description.launch"/>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="use_gyro" value="$(arg use_gyro)"/>
    <arg name="gyro_mode" value="$(arg gyro_mode)"/>
    <arg name="calibration" value="$(arg calibration)"/>
  </include>

  <!-- RPLidar A1: 8 Hz, 360 beams; the URDF's `laser` frame. -->
  <node if="$(eval lidar == 'rplidar')" pkg="mbot_bringup" type="lidar_driver" name="rplidar"
        args="rplidar_ros rplidarNode" output="screen" respawn="true" respawn_delay="5">
    <param name="serial_port" value="$(arg lidar_port)"/>
    <param name="serial_baudrate" type="int" value="115200"/>
    <param name="frame_id" value="laser"/>
    <param name="angle_compensate" value="true"/>
    <param name="inverted" value="false"/>
  </node>

  <include if="$(eval camera == 'opencv')" file="$(find mbot_vision)/launch/camera.launch">
    <arg name="device" value="$(arg camera_device)"/>
    <arg name="calibration" value="$(arg camera_calibration)"/>
  </include>
  <group if="$(arg vision)">
    <include file="$(find mbot_vision)/launch/tag_detector.launch"/>
    <include file="$(find mbot_vision)/launch/cone_detector.launch"/>
  </group>

  <include file="$(find mbot_bringup)/launch/stack.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="teleop" value="$(arg teleop)"/>
    <arg name="explore_config" value="$(arg explore_config)"/>
  </include>

  <!-- In teleop (no localization) map -> odom is the identity, so the map-frame views work; mode none
       leaves it to the including launch file (a mission's SLAM or MCL). -->
  <node if="$(eval mode == 'teleop')" pkg="mbot_bringup" type="static_tf" name="map_odom_identity">
    <rosparam param="transforms">[{parent: map, child: odom, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0}]</rosparam>
  </node>

  <arg name="_view" value="$(eval {'slam': 'mapping', 'localization': 'localization', 'navigation': 'navigation',
                                   'explore': 'explore'}.get(mode, 'vision' if str(vision).lower() in ('true', '1') else 'robot'))"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mbot_bringup)/rviz/$(arg _view).rviz"/>
</launch>
