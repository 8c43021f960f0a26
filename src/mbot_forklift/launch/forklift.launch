<launch>
  <!-- forklift_node: the `forklift` action server (PICK, PLACE, SET_HEIGHT, APPROACH), the lift
       loop (forklift/lift_encoder -> forklift/lift_pwm), forklift_state and markers.
       roslaunch mbot_forklift forklift.launch [params:=...]
       It needs: tag_detections (mbot_vision's tag_detector_node), odom, the lift link
       (mbot_bridge_node in control_mode:=host, or mbot_sim), and for PLACE planner_node
       (plan_path) and motion_controller_node (plan -> cmd_vel, follow_status).
       params: a YAML loaded after config/forklift_node.yaml (overrides, e.g. a calibrated lift).
       tag_topic: where the tag detections come from (default tag_detections). -->
  <arg name="params" default=""/>
  <arg name="tag_topic" default="tag_detections"/>
  <node pkg="mbot_forklift" type="forklift_node" name="forklift_node" output="screen">
    <remap from="tag_detections" to="$(arg tag_topic)"/>
    <rosparam command="load" file="$(find mbot_forklift)/config/forklift_node.yaml"/>
    <rosparam if="$(eval params != '')" command="load" file="$(arg params)"/>
  </node>
</launch>
