<?xml version="1.0"?>
<!--
  helistab canonical test body "reference" (not a real type; every number is chosen, not measured).
  Frame: REP-103, x forward, y left, z up, origin on the deck directly below the CoG, helicopter level.
  In helistab's body frame (origin at the nose-wheel contact N, x aft, y starboard, z up) this gives:
    mass 5000 kg; CoG (CGX, CGY, CGZ) = (4.0, 0.0, 1.6) m;
    principal inertia about the CoG (longitudinal, lateral, vertical) = (8000, 35000, 32000) kg m^2;
    contact points N (0, 0), P (5.0, -1.22), S (5.0, +1.22) m, i.e. FR = 5.0 m, LY = 1.22 m.
  Airframe collision and display shapes (chosen): cabin 5.5 m long, 2.0 m wide, 0.8 m above the deck; nose 1.2 m
  wide, 1.1 m up; tail boom 0.6 m wide, 1.6 m up; rotor head a 1.2 m disc at the hub. A roll about N-P or N-S meets
  the deck at 40.1 deg (the static tip-over angle is 31.5 deg); a pitch about P-S puts the tail boom on the deck at
  10.7 deg.
  Wheels are the links whose collision geometry is only spheres (radius 0.05 m); their lowest points are the
  contact points, all at z = 0.
  Massless frames for the force models (reference.toml): main_rotor_hub 3.5 m up above the CoG, its z axis the
  mast, tilted 5 deg forward; centre_of_pressure 1.0 m aft of the CoG, 1.8 m up; tail_rotor_hub 9.0 m aft of the
  CoG, 2.5 m up.
-->
<robot name="reference">
  <link name="fuselage">
    <inertial>
      <origin xyz="0 0 1.6" rpy="0 0 0"/>
      <mass value="5000"/>
      <inertia ixx="8000" ixy="0" ixz="0" iyy="35000" iyz="0" izz="32000"/>
    </inertial>
    <visual name="cabin">
      <origin xyz="1.25 0 1.85" rpy="0 0 0"/>
      <geometry><box size="5.5 2.0 2.1"/></geometry>
    </visual>
    <collision name="cabin">
      <origin xyz="1.25 0 1.85" rpy="0 0 0"/>
      <geometry><box size="5.5 2.0 2.1"/></geometry>
    </collision>
    <visual name="nose">
      <origin xyz="4.9 0 1.8" rpy="0 0 0"/>
      <geometry><box size="1.8 1.2 1.4"/></geometry>
    </visual>
    <collision name="nose">
      <origin xyz="4.9 0 1.8" rpy="0 0 0"/>
      <geometry><box size="1.8 1.2 1.4"/></geometry>
    </collision>
    <visual name="tail_boom">
      <origin xyz="-5.5 0 2.0" rpy="0 0 0"/>
      <geometry><box size="8.0 0.6 0.8"/></geometry>
    </visual>
    <collision name="tail_boom">
      <origin xyz="-5.5 0 2.0" rpy="0 0 0"/>
      <geometry><box size="8.0 0.6 0.8"/></geometry>
    </collision>
    <collision name="rotor_head">
      <origin xyz="0 0 5.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.6" length="0.4"/></geometry>
    </collision>
  </link>
  <link name="nose_wheel">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="port_wheel">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="starboard_wheel">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="nose_gear" type="fixed">
    <parent link="fuselage"/>
    <child link="nose_wheel"/>
    <origin xyz="4.0 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="port_gear" type="fixed">
    <parent link="fuselage"/>
    <child link="port_wheel"/>
    <origin xyz="-1.0 1.22 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="starboard_gear" type="fixed">
    <parent link="fuselage"/>
    <child link="starboard_wheel"/>
    <origin xyz="-1.0 -1.22 0.05" rpy="0 0 0"/>
  </joint>
  <link name="main_rotor_hub"/>
  <link name="centre_of_pressure"/>
  <link name="tail_rotor_hub"/>
  <joint name="mast" type="fixed">
    <parent link="fuselage"/>
    <child link="main_rotor_hub"/>
    <origin xyz="0 0 3.5" rpy="0 0.08726646259971647 0"/>
  </joint>
  <joint name="cop" type="fixed">
    <parent link="fuselage"/>
    <child link="centre_of_pressure"/>
    <origin xyz="-1.0 0 1.8" rpy="0 0 0"/>
  </joint>
  <joint name="tail_boom" type="fixed">
    <parent link="fuselage"/>
    <child link="tail_rotor_hub"/>
    <origin xyz="-9.0 0 2.5" rpy="0 0 0"/>
  </joint>
</robot>
