<!-- Cone detection: cone_detector_node with its shipped parameters.
     Arguments:
       camera       namespace of the camera topics (image_raw, camera_info)   default: camera
       scan         the laser scan used for the cross-check                    default: scan
       colours_file HSV colour table (empty: the shipped config/cone_colours.yaml)   default: ''
       cones_file   where the save_cones service writes the cones               default: cones.yaml
       onnx_model   a YOLO ONNX model instead of colour segmentation (empty: none)   default: ''
-->
<launch>
  <arg name="camera" default="camera"/>
  <arg name="scan" default="scan"/>
  <arg name="colours_file" default=""/>
  <arg name="cones_file" default="cones.yaml"/>
  <arg name="onnx_model" default=""/>
  <node pkg="mbot_vision" type="cone_detector_node" name="cone_detector" output="screen">
    <rosparam command="load" file="$(find mbot_vision)/config/cone_detector_node.yaml"/>
    <param name="colours_file" value="$(arg colours_file)"/>
    <param name="cones_file" value="$(arg cones_file)"/>
    <param name="onnx_model" value="$(arg onnx_model)" if="$(eval onnx_model != '')"/>
    <remap from="camera/image_raw" to="$(arg camera)/image_raw"/>
    <remap from="camera/camera_info" to="$(arg camera)/camera_info"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
