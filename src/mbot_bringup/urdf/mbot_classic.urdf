<?xml version="1.0"?>
<!-- The MBot Classic, plain URDF (Debian has no xacro). base_link sits at the centre of the wheel
     axle on the floor plane (REP 105/103: x forward, y left, z up). Lengths in metres.
     Wheel joints are fixed: nothing publishes joint_states for them, and the odometry node owns
     the robot's motion. Sensor poses here are the ones the simulator and the drivers assume. -->
<robot name="mbot_classic">
  <material name="deck"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="wheel"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="lidar"><color rgba="0.1 0.3 0.8 1"/></material>
  <material name="metal"><color rgba="0.7 0.7 0.7 1"/></material>
  <material name="camera"><color rgba="0.8 0.2 0.2 1"/></material>

  <link name="base_link"/>

  <!-- Chassis: three decks on standoffs -->
  <link name="bottom_deck">
    <visual><geometry><box size="0.20 0.13 0.004"/></geometry><material name="deck"/></visual>
    <collision><geometry><box size="0.20 0.13 0.004"/></geometry></collision>
    <inertial><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="bottom_deck_joint" type="fixed">
    <parent link="base_link"/><child link="bottom_deck"/><origin xyz="-0.01 0 0.045"/>
  </joint>
  <link name="middle_deck">
    <visual><geometry><box size="0.18 0.15 0.004"/></geometry><material name="deck"/></visual>
    <collision><geometry><box size="0.18 0.15 0.004"/></geometry></collision>
  </link>
  <joint name="middle_deck_joint" type="fixed">
    <parent link="base_link"/><child link="middle_deck"/><origin xyz="-0.01 0 0.095"/>
  </joint>
  <link name="top_deck">
    <visual><geometry><box size="0.16 0.14 0.004"/></geometry><material name="deck"/></visual>
    <collision><geometry><box size="0.16 0.14 0.004"/></geometry></collision>
  </link>
  <joint name="top_deck_joint" type="fixed">
    <parent link="base_link"/><child link="top_deck"/><origin xyz="-0.01 0 0.150"/>
  </joint>

  <!-- Wheels: radius 0.04185, track 0.1557 (base radius 0.07786) -->
  <link name="left_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.04185" length="0.025"/></geometry><material name="wheel"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.04185" length="0.025"/></geometry></collision>
  </link>
  <joint name="left_wheel_joint" type="fixed">
    <parent link="base_link"/><child link="left_wheel"/><origin xyz="0 0.07786 0.04185"/>
  </joint>
  <link name="right_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.04185" length="0.025"/></geometry><material name="wheel"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.04185" length="0.025"/></geometry></collision>
  </link>
  <joint name="right_wheel_joint" type="fixed">
    <parent link="base_link"/><child link="right_wheel"/><origin xyz="0 -0.07786 0.04185"/>
  </joint>
  <link name="caster">
    <visual><geometry><sphere radius="0.012"/></geometry><material name="metal"/></visual>
    <collision><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/><child link="caster"/><origin xyz="-0.085 0 0.012"/>
  </joint>

  <!-- Sensors -->
  <link name="laser">
    <visual><origin xyz="0 0 -0.012"/><geometry><cylinder radius="0.035" length="0.03"/></geometry><material name="lidar"/></visual>
    <collision><origin xyz="0 0 -0.012"/><geometry><cylinder radius="0.035" length="0.03"/></geometry></collision>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/><origin xyz="0 0 0.172" rpy="0 0 0"/>
  </joint>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/><child link="imu_link"/><origin xyz="0 0 0.05"/>
  </joint>
  <link name="camera_link">
    <visual><geometry><box size="0.01 0.025 0.025"/></geometry><material name="camera"/></visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/><child link="camera_link"/><origin xyz="0.08 0 0.10"/>
  </joint>
  <!-- Optical convention: z forward, x right, y down -->
  <link name="camera_optical"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/><child link="camera_optical"/><origin rpy="-1.5708 0 -1.5708"/>
  </joint>

  <!-- Forklift: forks at their lowest position -->
  <link name="fork_link">
    <visual><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.08 0.004"/></geometry><material name="metal"/></visual>
    <collision><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.08 0.004"/></geometry></collision>
  </link>
  <joint name="fork_joint" type="fixed">
    <parent link="base_link"/><child link="fork_link"/><origin xyz="0.10 0 0.02"/>
  </joint>
</robot>
