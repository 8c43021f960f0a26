<launch>
  <!-- The simulated MBot alone (mbot_bringup's sim.launch includes this). Run with use_sim_time:
       the node publishes /clock. -->
  <arg name="world" default="maze" doc="empty | convex | maze | path of a map_server YAML"/>
  <arg name="seed" default="1"/>
  <arg name="speedup" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_default.yaml"
       doc="what the virtual firmware believes about the motors"/>
  <arg name="config" default="$(find mbot_sim)/config/sim.yaml"/>
  <arg name="output" default="screen"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="mbot_sim" type="mbot_sim_node" name="mbot_sim" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam command="load" file="$(arg calibration)" ns="calibration"/>
    <param name="world" value="$(arg world)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="speedup" type="double" value="$(arg speedup)"/>
  </node>
</launch>
