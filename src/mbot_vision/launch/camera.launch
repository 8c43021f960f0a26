<launch>
  <!-- The MBot camera (mbot_vision camera_node): publishes $(arg camera)/image_raw and
       $(arg camera)/camera_info, stamped when each frame was grabbed, both with one header.
       device:      V4L2 index (0) or /dev/videoN, or a video file / image sequence to replay (default 0)
       calibration: camera_calibration YAML; empty: uncalibrated, camera_info zeros
                    (default config/camera_calibration.yaml: the simulated camera's intrinsics)
       width, height: requested frame size [px] (default 640 x 480; 0: the device's)
       fps:         requested frame rate, and a file's replay rate [Hz] (default 30)
       frame_id:    frame of both topics (default camera_optical, the URDF's optical frame)
       camera:      namespace of the two topics (default camera)
       config:      the node's other parameters (default config/camera_node.yaml)
       name:        node name (default camera) -->
  <arg name="device" default="0"/>
  <arg name="calibration" default="$(find mbot_vision)/config/camera_calibration.yaml"/>
  <arg name="width" default="640"/>
  <arg name="height" default="480"/>
  <arg name="fps" default="30.0"/>
  <arg name="frame_id" default="camera_optical"/>
  <arg name="camera" default="camera"/>
  <arg name="config" default="$(find mbot_vision)/config/camera_node.yaml"/>
  <arg name="name" default="camera"/>
  <node pkg="mbot_vision" type="camera_node" name="$(arg name)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="device" type="str" value="$(arg device)"/>
    <param name="calibration_file" type="str" value="$(arg calibration)"/>
    <param name="width" type="int" value="$(arg width)"/>
    <param name="height" type="int" value="$(arg height)"/>
    <param name="fps" type="double" value="$(arg fps)"/>
    <param name="frame_id" type="str" value="$(arg frame_id)"/>
    <remap from="camera/image_raw" to="$(arg camera)/image_raw"/>
    <remap from="camera/camera_info" to="$(arg camera)/camera_info"/>
  </node>
</launch>
