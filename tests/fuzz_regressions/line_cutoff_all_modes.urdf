<?xml version="1.0"?>
<!-- written by driveline: plain SI units -->
<robot name="hard_mounted">
  <gravity xyz="0 0 -9.81"/>
  <analysis step="0.0001" rho_inf="0.9" end_time="3" output_interval="0.001" settle_window="1" average_window="2" start="rest_equilibrium"/>
  <link name="HSP_R">
    <inertial>
      <mass value="1500"/>
      <inertia ixx="60" ixy="0" ixz="0" iyy="900" iyz="0" izz="900"/>
    </inertial>
  </link>
  <link name="HSP_L">
    <inertial>
      <mass value="1500"/>
      <inertia ixx="60" ixy="0" ixz="0" iyy="900" iyz="0" izz="900"/>
    </inertial>
  </link>
  <link name="1RG_UR">
    <inertial>
      <mass value="3500"/>
      <inertia ixx="1750" ixy="0" ixz="0" iyy="950" iyz="0" izz="950"/>
    </inertial>
  </link>
  <link name="1RG_LR">
    <inertial>
      <mass value="3500"/>
      <inertia ixx="1750" ixy="0" ixz="0" iyy="950" iyz="0" izz="950"/>
    </inertial>
  </link>
  <link name="1RG_UL">
    <inertial>
      <mass value="3500"/>
      <inertia ixx="1750" ixy="0" ixz="0" iyy="950" iyz="0" izz="950"/>
    </inertial>
  </link>
  <link name="1RG_LL">
    <inertial>
      <mass value="3500"/>
      <inertia ixx="1750" ixy="0" ixz="0" iyy="950" iyz="0" izz="950"/>
    </inertial>
  </link>
  <link name="LSP_UR">
    <inertial>
      <mass value="3000"/>
      <inertia ixx="185" ixy="0" ixz="0" iyy="340" iyz="0" izz="340"/>
    </inertial>
  </link>
  <link name="LSP_LR">
    <inertial>
      <mass value="3000"/>
      <inertia ixx="185" ixy="0" ixz="0" iyy="340" iyz="0" izz="340"/>
    </inertial>
  </link>
  <link name="LSP_UL">
    <inertial>
      <mass value="3000"/>
      <inertia ixx="185" ixy="0" ixz="0" iyy="340" iyz="0" izz="340"/>
    </inertial>
  </link>
  <link name="LSP_LL">
    <inertial>
      <mass value="3000"/>
      <inertia ixx="185" ixy="0" ixz="0" iyy="340" iyz="0" izz="340"/>
    </inertial>
  </link>
  <link name="2RG">
    <inertial>
      <mass value="22000"/>
      <inertia ixx="40000" ixy="0" ixz="0" iyy="22000" iyz="0" izz="22000"/>
    </inertial>
  </link>
  <link name="case">
    <inertial>
      <mass value="35000"/>
      <inertia ixx="160000" ixy="0" ixz="0" iyy="120000" iyz="0" izz="160000"/>
    </inertial>
  </link>
  <link name="propeller">
    <inertial>
      <mass value="30000"/>
      <inertia ixx="95000" ixy="0" ixz="0" iyy="50000" iyz="0" izz="50000"/>
    </inertial>
  </link>
  <joint name="HSP_R_floating" type="floating">
    <origin xyz="2.5 -2.395223 0" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="HSP_R"/>
  </joint>
  <joint name="HSP_L_floating" type="floating">
    <origin xyz="2.5 2.395223 0" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="HSP_L"/>
  </joint>
  <joint name="1RG_UR_floating" type="floating">
    <origin xyz="2 -1.861955 1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="1RG_UR"/>
  </joint>
  <joint name="1RG_LR_floating" type="floating">
    <origin xyz="2 -1.861955 -1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="1RG_LR"/>
  </joint>
  <joint name="1RG_UL_floating" type="floating">
    <origin xyz="2 1.861955 1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="1RG_UL"/>
  </joint>
  <joint name="1RG_LL_floating" type="floating">
    <origin xyz="2 1.861955 -1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="1RG_LL"/>
  </joint>
  <joint name="LSP_UR_floating" type="floating">
    <origin xyz="0 -1.861955 1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="LSP_UR"/>
  </joint>
  <joint name="LSP_LR_floating" type="floating">
    <origin xyz="0 -1.861955 -1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="LSP_LR"/>
  </joint>
  <joint name="LSP_UL_floating" type="floating">
    <origin xyz="0 1.861955 1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="LSP_UL"/>
  </joint>
  <joint name="LSP_LL_floating" type="floating">
    <origin xyz="0 1.861955 -1.075" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="LSP_LL"/>
  </joint>
  <joint name="2RG_floating" type="floating">
    <parent link="ground"/>
    <child link="2RG"/>
  </joint>
  <joint name="propeller_floating" type="floating">
    <origin xyz="-110 0 0" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="propeller"/>
  </joint>
  <joint name="case_mount" type="fixed">
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <parent link="ground"/>
    <child link="case"/>
    <axis xyz="1 0 0"/>
  </joint>
  <initial_velocity link="HSP_R" linear="0 0 0" angular="376.991 0 0"/>
  <initial_velocity link="HSP_L" linear="0 0 0" angular="376.991 0 0"/>
  <initial_velocity link="1RG_UR" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="1RG_LR" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="1RG_UL" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="1RG_LL" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="LSP_UR" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="LSP_LR" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="LSP_UL" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="LSP_LL" linear="0 0 0" angular="-75.3982 0 0"/>
  <initial_velocity link="2RG" linear="0 0 0" angular="14.66076111111111 0 0"/>
  <initial_velocity link="propeller" linear="0 0 0" angular="14.66076111111111 0 0"/>
  <bearing name="gB1" parent="case" child="HSP_R" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="10000000" axial_damping="1000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="0.6000000000000001 -2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB2" parent="case" child="HSP_R" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="10000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="1.4 -2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB3" parent="case" child="HSP_R" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="10000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="2 -2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB4" parent="case" child="HSP_R" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="10000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="2.4 -2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB5" parent="case" child="HSP_L" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="10000000" axial_damping="1000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="0.6000000000000001 2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB6" parent="case" child="HSP_L" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="10000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="1.4 2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB7" parent="case" child="HSP_L" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="10000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="2 2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB8" parent="case" child="HSP_L" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="10000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="2.4 2.395223 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB9" parent="case" child="1RG_UR" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="0.6000000000000001 -1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB10" parent="case" child="1RG_UR" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="1.4 -1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB11" parent="case" child="1RG_LR" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="0.6000000000000001 -1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB12" parent="case" child="1RG_LR" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="1.4 -1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB13" parent="case" child="1RG_UL" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="0.6000000000000001 1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB14" parent="case" child="1RG_UL" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="1.4 1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB15" parent="case" child="1RG_LL" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="0.6000000000000001 1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB16" parent="case" child="1RG_LL" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="1.4 1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB17" parent="case" child="LSP_UR" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-1.6 -1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB18" parent="case" child="LSP_UR" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-0.4 -1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB19" parent="case" child="LSP_LR" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-1.6 -1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB20" parent="case" child="LSP_LR" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-0.4 -1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB21" parent="case" child="LSP_UL" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-1.6 1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB22" parent="case" child="LSP_UL" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-0.4 1.861955 1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB23" parent="case" child="LSP_LL" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-1.6 1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="gB24" parent="case" child="LSP_LL" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-0.4 1.861955 -1.075" rpy="0 0 0"/>
  </bearing>
  <bearing name="GB1" parent="case" child="2RG" radial_stiffness="1000000000" axial_stiffness="100000000" radial_damping="100000000" axial_damping="10000000" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-1.8 0 0" rpy="0 0 0"/>
  </bearing>
  <bearing name="GB2" parent="case" child="2RG" radial_stiffness="1000000000" axial_stiffness="0" radial_damping="100000000" axial_damping="0" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-0.19999999999999996 0 0" rpy="0 0 0"/>
  </bearing>
  <load name="GT_R" type="constant" link="HSP_R" force="0 0 0" torque="58357.5 0 0" frame="global">
    <origin xyz="1.1 0 0" rpy="0 0 0"/>
  </load>
  <load name="GT_L" type="constant" link="HSP_L" force="0 0 0" torque="58357.5 0 0" frame="global">
    <origin xyz="1.1 0 0" rpy="0 0 0"/>
  </load>
  <load name="propeller_law" type="propeller" link="propeller" reference="ground" p_max="44000000" w_max="14.6608"/>
  <coupling_joint name="CJ_R" parent="ground" child="HSP_R" axial_stiffness="882000" bending_stiffness="38842" length="3.5351698682561206" translational_damping="1000" rotational_damping="10">
    <origin xyz="3.6 -2.395223 0" rpy="0 0 0"/>
    <limits dx_min="-0.0202" dx_max="0.00883" dy="0.024" dz="0.024" theta_y="0.009599310885968814" theta_z="0.009599310885968814"/>
  </coupling_joint>
  <coupling_joint name="CJ_L" parent="ground" child="HSP_L" axial_stiffness="882000" bending_stiffness="38842" length="3.5351698682561206" translational_damping="1000" rotational_damping="10">
    <origin xyz="3.6 2.395223 0" rpy="0 0 0"/>
    <limits dx_min="-0.0202" dx_max="0.00883" dy="0.024" dz="0.024" theta_y="0.009599310885968814" theta_z="0.009599310885968814"/>
  </coupling_joint>
  <gear_mesh name="M1_UR" pinion="HSP_R" gear="1RG_UR" carrier="case" type="external" pinion_radius="0.2" gear_radius="1" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="396000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M2_UR" pinion="LSP_UR" gear="2RG" carrier="case" type="external" pinion_radius="0.35" gear_radius="1.8" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="2070000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="-1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M1_LR" pinion="HSP_R" gear="1RG_LR" carrier="case" type="external" pinion_radius="0.2" gear_radius="1" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="396000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M2_LR" pinion="LSP_LR" gear="2RG" carrier="case" type="external" pinion_radius="0.35" gear_radius="1.8" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="2070000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="-1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M1_UL" pinion="HSP_L" gear="1RG_UL" carrier="case" type="external" pinion_radius="0.2" gear_radius="1" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="396000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M2_UL" pinion="LSP_UL" gear="2RG" carrier="case" type="external" pinion_radius="0.35" gear_radius="1.8" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="2070000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="-1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M1_LL" pinion="HSP_L" gear="1RG_LL" carrier="case" type="external" pinion_radius="0.2" gear_radius="1" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="396000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <gear_mesh name="M2_LL" pinion="LSP_LL" gear="2RG" carrier="case" type="external" pinion_radius="0.35" gear_radius="1.8" normal_pressure_angle="0.3490658503988659" helix="double" helix_angle="0.5235987755982988" torsional_stiffness="2070000000" damping_ratio="0.05" backlash="0" loaded_flank="driving_pinion">
    <origin xyz="-1 0 0" rpy="0 0 0"/>
  </gear_mesh>
  <quill_shaft name="Q_UR" parent="1RG_UR" child="LSP_UR" length="2" outer_diameter="0.2" inner_diameter="0" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" split_mass="false" damping_time="0.0002">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </quill_shaft>
  <quill_shaft name="Q_LR" parent="1RG_LR" child="LSP_LR" length="2" outer_diameter="0.2" inner_diameter="0" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" split_mass="false" damping_time="0.0002">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </quill_shaft>
  <quill_shaft name="Q_UL" parent="1RG_UL" child="LSP_UL" length="2" outer_diameter="0.2" inner_diameter="0" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" split_mass="false" damping_time="0.0002">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </quill_shaft>
  <quill_shaft name="Q_LL" parent="1RG_LL" child="LSP_LL" length="2" outer_diameter="0.2" inner_diameter="0" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" split_mass="false" damping_time="0.0002">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </quill_shaft>
  <flexible_body name="shaft_line" cutoff_frequency="250e300" modal_damping="0.02">
    <origin xyz="-1 0 0" rpy="0 0 3.141592653589793"/>
    <segment x_start="0" x_end="109" outer_diameter="0.6" inner_diameter="0.25" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" max_element_length="0.25"/>
    <interface name="flange" station="0" link="2RG" connection="fixed"/>
    <interface name="propeller_flange" station="109" link="propeller" connection="fixed"/>
    <support name="TB" station="2" type="lateral_axial"/>
    <support name="B1" station="11" type="lateral"/>
    <support name="B2" station="21" type="lateral"/>
    <support name="B3" station="32" type="lateral"/>
    <support name="B4" station="42.5" type="lateral"/>
    <support name="B5" station="53.5" type="lateral"/>
    <support name="B6" station="64" type="lateral"/>
    <support name="B7" station="75" type="lateral"/>
    <support name="B8" station="85" type="lateral"/>
    <support name="B9" station="96" type="lateral"/>
    <support name="B10" station="106.5" type="lateral"/>
  </flexible_body>
  <output type="speed" link="2RG" axis="1 0 0"/>
  <output type="element" element="M1_UR" quantity="transmission_error_rad"/>
  <output type="element" element="M2_UR" quantity="transmission_error_rad"/>
  <output type="element" element="gB1" quantity="force_magnitude_n"/>
  <output type="element" element="TB" quantity="force_z_n"/>
  <output type="element" element="GB1" quantity="force_magnitude_n"/>
  <output type="element" element="GB2" quantity="force_magnitude_n"/>
</robot>
