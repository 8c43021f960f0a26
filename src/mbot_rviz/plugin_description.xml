<library path="lib/libmbot_rviz">
  <class name="mbot_rviz/MBotPanel" type="mbot_rviz::MBotPanel" base_class_type="rviz::Panel">
    <description>The MBot panel: localization, exploration, battery, link and forklift status, the last error, and buttons for the nodes' services and the forklift action.</description>
  </class>
</library>
