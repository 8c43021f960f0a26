<launch>
  <!-- Saves the next message on `map` to a file and exits. -->
  <arg name="file" default="map.yaml"/>
  <node pkg="mbot_mapping" type="map_saver" name="map_saver" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_mapping)/config/map_saver.yaml"/>
    <param name="file" value="$(arg file)"/>
  </node>
</launch>
