<launch>
  <!-- The laptop side of robot + laptop: rviz with the view of the robot's mode, and keyboard
       teleop in this terminal. The robot runs the master (robot.launch with teleop:=false);
       first, in every terminal on both machines: source mbot_env.sh ROBOT_HOST, then
       rosrun mbot_bringup mbot_check_network (see the README, "Robot + laptop").
       roslaunch mbot_bringup laptop.launch view:=mapping
         view         robot | mapping | localization | navigation | explore | vision | event1 | event2
                      (the rviz configs in rviz/; robot: the robot model, scan and odometry)
         rviz_config  another rviz config file (overrides view)
         teleop       keyboard teleop here (true; false when the robot drives itself) -->
  <arg name="view" default="robot"/>
  <arg name="rviz_config" default=""/>
  <arg name="teleop" default="true"/>
  <arg name="rviz" default="true"/>
  <arg name="_rviz_config" value="$(eval rviz_config if rviz_config.strip() else
                                         find('mbot_bringup') + '/rviz/' + view + '.rviz')"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="$(anon rviz)" args="-d $(arg _rviz_config)"/>
  <node if="$(arg teleop)" pkg="mbot_bringup" type="teleop_keyboard" name="teleop_keyboard" output="screen">
    <rosparam command="load" file="$(find mbot_bringup)/config/teleop_keyboard.yaml"/>
  </node>
</launch>
