<?xml version="1.0"?>
<!--
  helistab type "as332l2": Airbus (Aerospatiale) AS332 L2 Super Puma-like. Sources and estimates:
    mass 9300 kg: the AS332 L2 maximum take-off mass (as quoted in the issue);
    wheelbase 5.3 m, track 3.0 m: approximate, UNVERIFIED;
    CoG 4.5 m aft of the nose-wheel contact (85 % of the wheelbase), on the centreline, 1.9 m above the deck:
      ILLUSTRATIVE;
    inertia about the CoG (roll, pitch, yaw) = (15700, 62900, 58100) kg m^2: radii of gyration 1.3, 2.6, 2.5 m
      assumed, ILLUSTRATIVE;
    wheel radius 0.35 m: ILLUSTRATIVE;
    main-rotor hub 2.5 m above the CoG: ESTIMATE; mast tilt 5 deg forward: the paper, section 5.2 (alpha_s from
      about -5 deg head-on, alpha_s = gamma, to +5 deg tail-on);
    tail-rotor hub 9.1 m aft of the main hub (length 18.7 m rotors turning minus the 16.2 m rotor's radius 8.1 m
      and the 3.05 m tail rotor's radius): ESTIMATE; 2.3 m above the CoG: ILLUSTRATIVE;
    centre of pressure 0.6 m aft of the CoG, 2.0 m above the deck: ILLUSTRATIVE.
    airframe collision and display shapes (ILLUSTRATIVE clearances): cabin 7.2 m long, 2.4 m wide, 1.0 m above the deck; nose 1.4 m wide, 1.2 m up; tail boom 0.7 m wide, 1.85 m up; rotor head a 1.4 m disc at the hub;
      a roll about N-P or N-S meets the deck at 41.5 deg (static tip-over 38.3 deg); a pitch about P-S puts the tail boom on the deck at 11.7 deg.
  Frame: REP-103, x forward, y left, z up, origin on the deck directly below the CoG, helicopter level.
  Wheels are the links whose collision geometry is only spheres; their lowest points are the contact points.
  Massless frames for the force models (as332l2.toml): main_rotor_hub (its z axis the mast, tilted forward),
  centre_of_pressure, tail_rotor_hub. Plain URDF: no custom tags.
-->
<robot name="as332l2">
  <link name="fuselage">
    <inertial>
      <origin xyz="0 0 1.9" rpy="0 0 0"/>
      <mass value="9300"/>
      <inertia ixx="15700" ixy="0" ixz="0" iyy="62900" iyz="0" izz="58100"/>
    </inertial>
    <visual name="cabin">
      <origin xyz="1.3 0 2.0" rpy="0 0 0"/>
      <geometry><box size="7.2 2.4 2.0"/></geometry>
    </visual>
    <collision name="cabin">
      <origin xyz="1.3 0 2.0" rpy="0 0 0"/>
      <geometry><box size="7.2 2.4 2.0"/></geometry>
    </collision>
    <visual name="nose">
      <origin xyz="5.6 0 1.9" rpy="0 0 0"/>
      <geometry><box size="1.6 1.4 1.4"/></geometry>
    </visual>
    <collision name="nose">
      <origin xyz="5.6 0 1.9" rpy="0 0 0"/>
      <geometry><box size="1.6 1.4 1.4"/></geometry>
    </collision>
    <visual name="tail_boom">
      <origin xyz="-5.5 0 2.3" rpy="0 0 0"/>
      <geometry><box size="8.6 0.7 0.9"/></geometry>
    </visual>
    <collision name="tail_boom">
      <origin xyz="-5.5 0 2.3" rpy="0 0 0"/>
      <geometry><box size="8.6 0.7 0.9"/></geometry>
    </collision>
    <collision name="rotor_head">
      <origin xyz="0 0 4.4" rpy="0 0 0"/>
      <geometry><cylinder radius="0.7" length="0.4"/></geometry>
    </collision>
  </link>
  <link name="nose_wheel">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.35"/></geometry></collision>
  </link>
  <link name="port_wheel">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.35"/></geometry></collision>
  </link>
  <link name="starboard_wheel">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.35"/></geometry></collision>
  </link>
  <joint name="nose_gear" type="fixed">
    <parent link="fuselage"/><child link="nose_wheel"/>
    <origin xyz="4.5 0 0.35" rpy="0 0 0"/>
  </joint>
  <joint name="port_gear" type="fixed">
    <parent link="fuselage"/><child link="port_wheel"/>
    <origin xyz="-0.8 1.5 0.35" rpy="0 0 0"/>
  </joint>
  <joint name="starboard_gear" type="fixed">
    <parent link="fuselage"/><child link="starboard_wheel"/>
    <origin xyz="-0.8 -1.5 0.35" rpy="0 0 0"/>
  </joint>
  <link name="main_rotor_hub"/>
  <link name="centre_of_pressure"/>
  <link name="tail_rotor_hub"/>
  <joint name="mast" type="fixed">
    <parent link="fuselage"/><child link="main_rotor_hub"/>
    <origin xyz="0 0 4.4" rpy="0 0.08726646259971647 0"/>
  </joint>
  <joint name="cop" type="fixed">
    <parent link="fuselage"/><child link="centre_of_pressure"/>
    <origin xyz="-0.6 0 2.0" rpy="0 0 0"/>
  </joint>
  <joint name="tail_boom" type="fixed">
    <parent link="fuselage"/><child link="tail_rotor_hub"/>
    <origin xyz="-9.1 0 4.2" rpy="0 0 0"/>
  </joint>
</robot>
