<?xml version="1.0"?>
<!-- a propeller blade count of 2.5: not an integer >= 1 -->
<robot name="gear_pair">
  <analysis step="1e-4 s" rho_inf="0.9" end_time="2 s" output_interval="1e-3 s"/>
  <link name="pinion">
    <inertial>
      <mass value="50"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="0.6" iyz="0" izz="0.6"/>
    </inertial>
  </link>
  <link name="gear">
    <inertial>
      <mass value="400"/>
      <inertia ixx="32" ixy="0" ixz="0" iyy="18" iyz="0" izz="18"/>
    </inertial>
  </link>
  <joint name="pinion_pose" type="floating">
    <parent link="ground"/>
    <child link="pinion"/>
  </joint>
  <joint name="gear_pose" type="floating">
    <parent link="ground"/>
    <child link="gear"/>
    <origin xyz="0 0.5 0"/>
  </joint>
  <bushing name="pinion_aft" parent="ground" child="pinion">
    <origin xyz="-0.3 0 0"/>
    <stiffness x="1e8 N/m" y="1e9 N/m" z="1e9 N/m"/>
    <damping x="1e5 N s/m" y="1e5 N s/m" z="1e5 N s/m"/>
  </bushing>
  <bushing name="pinion_fore" parent="ground" child="pinion">
    <origin xyz="0.3 0 0"/>
    <stiffness x="1e8 N/m" y="1e9 N/m" z="1e9 N/m"/>
    <damping x="1e5 N s/m" y="1e5 N s/m" z="1e5 N s/m"/>
  </bushing>
  <bushing name="gear_aft" parent="ground" child="gear">
    <origin xyz="-0.3 0.5 0"/>
    <stiffness x="1e8 N/m" y="1e9 N/m" z="1e9 N/m"/>
    <damping x="1e5 N s/m" y="1e5 N s/m" z="1e5 N s/m"/>
  </bushing>
  <bushing name="gear_fore" parent="ground" child="gear">
    <origin xyz="0.3 0.5 0"/>
    <stiffness x="1e8 N/m" y="1e9 N/m" z="1e9 N/m"/>
    <damping x="1e5 N s/m" y="1e5 N s/m" z="1e5 N s/m"/>
  </bushing>
  <gear_mesh name="mesh" pinion="pinion" gear="gear" carrier="ground" type="external" pinion_radius="0.1 m" gear_radius="0.4 m" transverse_pressure_angle="20 deg" helix="spur" line_of_action_stiffness="1e9 N/m" line_of_action_damping="1e4 N s/m"/>
  <load name="drive" type="constant" link="pinion" torque="10000 0 0 N m"/>
  <load name="brake" type="propeller" link="gear" p_max="4 MW" w_max="100 rad/s" blades="2.5"/> <!-- error -->
  <output type="speed" link="gear" axis="1 0 0"/>
</robot>
