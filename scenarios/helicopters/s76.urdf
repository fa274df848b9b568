<?xml version="1.0"?>
<!--
  helistab type "s76": Sikorsky S-76C++-like. Sources and estimates, number by number:
    mass 5307 kg: the S-76C++ maximum gross weight (Sikorsky data, as quoted in the issue);
    wheelbase 5.0 m, track 2.44 m: approximate published figures, UNVERIFIED;
    CoG 4.25 m aft of the nose-wheel contact (85 % of the wheelbase: the mains carry ~85 % of the weight, typical of
      nose-wheel tricycles), on the centreline, 1.5 m above the deck: ILLUSTRATIVE;
    inertia about the CoG (roll, pitch, yaw) = (6400, 28000, 25700) kg m^2: radii of gyration 1.1, 2.3, 2.2 m
      assumed, ILLUSTRATIVE;
    wheel radius 0.3 m: ILLUSTRATIVE; contact points as above.
    main-rotor hub 2.5 m above the CoG (overall height 4.42 m to the rotor head): ESTIMATE; mast tilt 5 deg forward:
      ILLUSTRATIVE (the paper gives the AS332's, section 5.2);
    tail-rotor hub 8.08 m aft of the main hub (overall length 16.0 m rotors turning, minus the 13.41 m rotor's
      radius 6.705 m and the 2.44 m tail rotor's radius): ESTIMATE; 2.2 m above the CoG: ILLUSTRATIVE;
    centre of pressure 0.5 m aft of the CoG, 1.6 m above the deck: ILLUSTRATIVE.
    airframe collision and display shapes (ILLUSTRATIVE clearances): cabin 5.5 m long, 1.9 m wide, 0.9 m above the deck; nose 1.1 m wide, 1.1 m up; tail boom 0.6 m wide, 1.5 m up; rotor head a 1.2 m disc at the hub;
      a roll about N-P or N-S meets the deck at 50.7 deg (static tip-over 40.0 deg); a pitch about P-S puts the tail boom on the deck at 10.6 deg.
  Frame: REP-103, x forward, y left, z up, origin on the deck directly below the CoG, helicopter level.
  Wheels are the links whose collision geometry is only spheres; their lowest points are the contact points.
  Massless frames for the force models (s76.toml): main_rotor_hub (its z axis the mast, tilted forward),
  centre_of_pressure, tail_rotor_hub. Plain URDF: no custom tags.
-->
<robot name="s76">
  <link name="fuselage">
    <inertial>
      <origin xyz="0 0 1.5" rpy="0 0 0"/>
      <mass value="5307"/>
      <inertia ixx="6400" ixy="0" ixz="0" iyy="28000" iyz="0" izz="25700"/>
    </inertial>
    <visual name="cabin">
      <origin xyz="1.25 0 1.7" rpy="0 0 0"/>
      <geometry><box size="5.5 1.9 1.6"/></geometry>
    </visual>
    <collision name="cabin">
      <origin xyz="1.25 0 1.7" rpy="0 0 0"/>
      <geometry><box size="5.5 1.9 1.6"/></geometry>
    </collision>
    <visual name="nose">
      <origin xyz="5.2 0 1.65" rpy="0 0 0"/>
      <geometry><box size="2.4 1.1 1.1"/></geometry>
    </visual>
    <collision name="nose">
      <origin xyz="5.2 0 1.65" rpy="0 0 0"/>
      <geometry><box size="2.4 1.1 1.1"/></geometry>
    </collision>
    <visual name="tail_boom">
      <origin xyz="-5.0 0 1.9" rpy="0 0 0"/>
      <geometry><box size="7.6 0.6 0.8"/></geometry>
    </visual>
    <collision name="tail_boom">
      <origin xyz="-5.0 0 1.9" rpy="0 0 0"/>
      <geometry><box size="7.6 0.6 0.8"/></geometry>
    </collision>
    <collision name="rotor_head">
      <origin xyz="0 0 4.0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.6" length="0.4"/></geometry>
    </collision>
  </link>
  <link name="nose_wheel">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.3"/></geometry></collision>
  </link>
  <link name="port_wheel">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.3"/></geometry></collision>
  </link>
  <link name="starboard_wheel">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.3"/></geometry></collision>
  </link>
  <joint name="nose_gear" type="fixed">
    <parent link="fuselage"/><child link="nose_wheel"/>
    <origin xyz="4.25 0 0.3" rpy="0 0 0"/>
  </joint>
  <joint name="port_gear" type="fixed">
    <parent link="fuselage"/><child link="port_wheel"/>
    <origin xyz="-0.75 1.22 0.3" rpy="0 0 0"/>
  </joint>
  <joint name="starboard_gear" type="fixed">
    <parent link="fuselage"/><child link="starboard_wheel"/>
    <origin xyz="-0.75 -1.22 0.3" rpy="0 0 0"/>
  </joint>
  <link name="main_rotor_hub"/>
  <link name="centre_of_pressure"/>
  <link name="tail_rotor_hub"/>
  <joint name="mast" type="fixed">
    <parent link="fuselage"/><child link="main_rotor_hub"/>
    <origin xyz="0 0 4.0" rpy="0 0.08726646259971647 0"/>
  </joint>
  <joint name="cop" type="fixed">
    <parent link="fuselage"/><child link="centre_of_pressure"/>
    <origin xyz="-0.5 0 1.6" rpy="0 0 0"/>
  </joint>
  <joint name="tail_boom" type="fixed">
    <parent link="fuselage"/><child link="tail_rotor_hub"/>
    <origin xyz="-8.08 0 3.7" rpy="0 0 0"/>
  </joint>
</robot>
