<?xml version="1.0"?>
<!-- an interface station beyond the end of the beam line -->
<robot name="bad">
  <link name="case">
    <inertial>
      <mass value="1000"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="case_pose" type="floating">
    <parent link="ground"/>
    <child link="case"/>
    <origin xyz="0 0 0"/>
  </joint>
  <link name="shaft">
    <inertial>
      <mass value="100"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="shaft_pose" type="floating">
    <parent link="ground"/>
    <child link="shaft"/>
    <origin xyz="0 0 0"/>
  </joint>
  <bearing name="GB1" parent="case" child="shaft" radial_stiffness="1e9 N/m" axial_stiffness="1e8 N/m"/>
  <flexible_body name="line" modes="12">
    <segment x_start="0" x_end="10e300" outer_diameter="0.6" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850" max_element_length="0.25"/>
    <interface name="flange" station="12" link="shaft"/> <!-- error -->
  </flexible_body>
</robot>
