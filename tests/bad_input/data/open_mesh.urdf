<?xml version="1.0"?>
<!-- The reference type with a tail fin whose STL mesh has a hole (three faces of a tetrahedron): refused. -->
<robot name="open_mesh">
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
  <link name="tail_fin">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="open_fin.stl"/></geometry>
    </collision>
  </link>
  <joint name="fin" type="fixed">
    <parent link="fuselage"/>
    <child link="tail_fin"/>
    <origin xyz="-9.0 0 2.0" rpy="0 0 0"/>
  </joint>
</robot>
