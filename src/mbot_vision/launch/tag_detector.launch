<launch>
  <!-- AprilTag detection with pose and covariance (mbot_vision tag_detector_node).
       camera:    namespace of the camera topics: subscribes $(arg camera)/image_raw and
                  $(arg camera)/camera_info (default camera)
       config:    the node's parameter file (default config/tag_detector_node.yaml)
       tag_sizes: per-id tag sizes (default config/tag_sizes.yaml)
       publish_tf: tf camera frame -> tag_<id> (default true)
       name:      node name (default tag_detector) -->
  <arg name="camera" default="camera"/>
  <arg name="config" default="$(find mbot_vision)/config/tag_detector_node.yaml"/>
  <arg name="tag_sizes" default="$(find mbot_vision)/config/tag_sizes.yaml"/>
  <arg name="publish_tf" default="true"/>
  <arg name="name" default="tag_detector"/>
  <node pkg="mbot_vision" type="tag_detector_node" name="$(arg name)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="tag_sizes_file" value="$(arg tag_sizes)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <remap from="camera/image_raw" to="$(arg camera)/image_raw"/>
    <remap from="camera/camera_info" to="$(arg camera)/camera_info"/>
  </node>
</launch>
