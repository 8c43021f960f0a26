<launch>
  <!-- Serves a map file (map_server .yaml or BotLab .map): latched `map`, `map_metadata`,
       `static_map`. -->
  <arg name="map_file" default="" doc="required: a map_server .yaml or BotLab .map file"/>
  <arg name="frame_id" default="map"/>
  <node pkg="mbot_mapping" type="map_server" name="map_server" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_mapping)/config/map_server.yaml"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
  </node>
</launch>
