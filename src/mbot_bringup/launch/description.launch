<launch>
  <!-- The robot model and its static sensor frames (base_link -> laser, imu_link, camera_link,
       camera_optical, fork_link, decks, wheels). -->
  <param name="robot_description" textfile="$(find mbot_bringup)/urdf/mbot_classic.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="10.0"/>
  </node>
</launch>
