<?xml version="1.0"?>
<!-- A tour of every element of the scenario format (see scenarios/README.md); not a physical model
     (its geometry and constraints are chosen to exercise the reader, not to be consistent): it is
     read, validated and written back by the tests, and deliberately not compiled. -->
<robot name="feature_tour">
  <material name="steel">
    <color rgba="0.6 0.6 0.65 1"/>
  </material>
  <gravity xyz="0 0 -9.81 m/s^2"/>
  <analysis step="5e-5 s" rho_inf="0.8" end_time="3 s" output_interval="1 ms" settle_window="1 s"
            settle_tolerance="1e-6" average_window="2 s" steady_tolerance="1e-9"/>

  <link name="case">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="35000"/>
      <inertia ixx="1.6e5" ixy="0" ixz="0" iyy="1.2e5" iyz="0" izz="1.6e5"/>
    </inertial>
    <visual name="case_box">
      <geometry><box size="4 3 2"/></geometry>
      <material name="steel"/>
    </visual>
  </link>
  <link name="shaft">
    <density value="7850 kg/m^3"/>
    <visual>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.2" length="2" inner_radius="0.05"/></geometry>
      <material name="blue"><color rgba="0 0 1 1"/></material>
    </visual>
    <collision name="tube">
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.2" length="2" inner_radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="hub">
    <density value="7850"/>
    <collision>
      <origin xyz="-0.05 -0.1 -0.15"/>
      <geometry><mesh filename="../assets/box_1x2x3.obj" scale="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <link name="idler">
    <density value="7850 kg/m^3"/>
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.1 0.2 0.2"/></geometry></collision>
  </link>
  <link name="ground"/>

  <joint name="case_pose" type="floating">
    <parent link="ground"/>
    <child link="case"/>
    <origin xyz="1 0 0"/>
  </joint>
  <joint name="shaft_bearing" type="continuous">
    <parent link="case"/>
    <child link="shaft"/>
    <origin xyz="0 0 0.5"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="shaft"/>
    <child link="hub"/>
    <origin xyz="1.05 0 0"/>
  </joint>
  <joint name="idler_bearing" type="revolute">
    <parent link="case"/>
    <child link="idler"/>
    <origin xyz="0 0.5 0.5"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e9" upper="1e9" effort="1e6" velocity="1e3"/>
  </joint>
  <loop_joint name="hub_lock" type="fixed" parent="case" child="hub">
    <origin xyz="1.05 0 0.5"/>
  </loop_joint>

  <marker name="tip" link="shaft">
    <origin xyz="1 0 0" rpy="0 0 0.1"/>
  </marker>
  <initial_velocity link="shaft" angular="3600 0 0 rpm"/>
  <initial_velocity link="hub" linear="0 0 0" angular="376.99111843077515 0 0"/>

  <bushing name="soft_mount" parent="ground" child="case">
    <origin xyz="1 0 -1"/>
    <stiffness_matrix values="1e7 1e5 0 0 0 0  1e5 1e7 0 0 0 0  0 0 1e8 0 0 0  0 0 0 1e6 0 0  0 0 0 0 1e6 0  0 0 0 0 0 1e6"/>
    <damping x="1e4" y="1e4" z="1e5 N s/m" rx="10" ry="10" rz="10 N m s/rad"/>
    <preload z="3.4e5 N"/>
    <curve dof="z" deflection="-0.01 0 0.01 m" force="-2e6 0 1e6 N"/>
  </bushing>
  <bushing name="spin_bushing" parent="case" child="idler">
    <origin xyz="0.5 0.5 0.5"/>
    <stiffness x="1e8 N/m" y="1e8" z="1e8" ry="1e5 N m/deg"/>
    <free_spin axis="x"/>
  </bushing>
  <bearing name="GB1" parent="case" child="shaft" radial_stiffness="1e9 N/m" axial_stiffness="1e8 N/m"
           radial_damping="1e8 N s/m" axial_damping="1e6" tilt_stiffness="0" tilt_damping="0">
    <origin xyz="-0.8 0 0.5"/>
  </bearing>
  <bearing name="GB2" parent="case" child="shaft" radial_stiffness="1 kN/mm">
    <origin xyz="0.8 0 0.5"/>
  </bearing>
  <torsional_spring name="quill_twist" parent="shaft" child="idler" stiffness="300 N m/deg" damping="1"/>
  <prescribed_speed name="motor" parent="ground" child="idler">
    <origin xyz="1 0.5 0.5"/>
    <table time="0 1 2 s" speed="0 600 600 rpm"/>
  </prescribed_speed>
  <prescribed_speed name="spin" child="hub" speed="100 rad/s"/>
  <load name="push" type="constant" link="hub" force="0 0 -1 kN" torque="10 0 0" frame="local">
    <origin xyz="0 0 0.1"/>
  </load>
  <load name="propeller" type="propeller" link="shaft" p_max="44 MW" w_max="140 rpm"/>
  <load name="fan" type="quadratic" link="idler" reference="case" t0="100" w0="50"/>
  <load name="drag" type="linear" link="hub" c="0.5"/>
  <load name="brake" type="table" link="idler">
    <table speed="-100 0 100" torque="50 0 -50"/>
  </load>
  <mount name="A1" link="case" axis="0 0 1" axial_stiffness="1e8" radial_stiffness="1e7" damping_time="1 ms" chocked="true">
    <origin xyz="1.7 2.1108 0.7"/>
  </mount>
  <mount name="B1" link="case" axis="1 0 0" axial_stiffness="1e8" radial_stiffness="1e7"
         axial_damping="1e5" radial_damping="1e4">
    <origin xyz="1.3 0.84115 0.7 m"/>
  </mount>
  <coupling_joint name="CJ_R" parent="ground" child="shaft" axial_stiffness="8.82e5 N/m"
                  bending_stiffness="38842 N m/rad" length="3.5355 m" translational_damping="1e3"
                  rotational_damping="10">
    <origin xyz="3.6 0 0.5"/>
    <limits dx_min="-20.2 mm" dx_max="8.83 mm" dy="24 mm" dz="24 mm" theta_y="0.55 deg" theta_z="0.55 deg"/>
  </coupling_joint>
  <gear_mesh name="M1" pinion="shaft" gear="idler" carrier="case" type="external" pinion_radius="0.2"
             gear_radius="1.0" normal_pressure_angle="20 deg" helix="double" helix_angle="30 deg"
             torsional_stiffness="3.96e8 N m/rad" damping_ratio="0.05" backlash="0.1 mm" pinion_teeth="27">
    <origin xyz="0 0.25 0.5"/>
    <stiffness_harmonic order="1" amplitude="0.1" phase="0.5 rad"/>
    <te_harmonic order="2" amplitude="1e-6 rad"/>
  </gear_mesh>
  <gear_mesh name="M2" pinion="shaft" gear="idler" carrier="case" type="internal" pinion_radius="0.2"
             gear_radius="1.0" transverse_pressure_angle="20 deg" helix="single" helix_angle="15 deg" hand="left"
             damping="100">
    <iso6336 normal_module="8 mm" teeth="25 125" face_width="0.2" profile_shift="0.1 -0.1" elastic_modulus="206 206 GPa"/>
  </gear_mesh>
  <quill_shaft name="Q1" parent="shaft" child="idler" length="2 m" outer_diameter="0.2 m" youngs_modulus="210 GPa"
               shear_modulus="80.8 GPa" density="7850" split_mass="true">
    <origin xyz="-1 0 0"/>
  </quill_shaft>
  <flexible_body name="line" cutoff_frequency="300 Hz" modal_damping="0.02">
    <origin xyz="0 0 0.5" rpy="0 0 3.141592653589793"/>
    <segment x_start="1" x_end="5" outer_diameter="0.6" inner_diameter="0.25" youngs_modulus="210 GPa"
             shear_modulus="80.8 GPa" density="7850" max_element_length="0.25"/>
    <segment x_start="5" x_end="10" outer_diameter="0.6" youngs_modulus="210 GPa"
             shear_modulus="80.8 GPa" density="7850" max_element_length="1e-6"/>
    <point_mass name="propeller_mass" station="10" mass="30 t" polar_inertia="95000" diametral_inertia="50000"/>
    <interface name="line_flange" station="1" link="hub" connection="fixed"/>
    <interface name="line_tail" station="10" link="ground" connection="bushing">
      <stiffness x="1e9" y="1e9" z="1e9"/>
      <damping x="1e5"/>
    </interface>
    <support name="TB" station="3" type="lateral_axial"/>
    <support name="B1_line" station="8"/>
  </flexible_body>
  <flexible_body name="imported_line" modes="4">
    <import mass="../assets/toy_beam_m.mtx" stiffness="../assets/toy_beam_k.mtx"/>
    <fe_node station="0" first_dof="0"/>
    <fe_node station="1" first_dof="6"/>
    <interface name="imp_end" station="1" link="idler"/>
    <support name="imp_support" station="0" type="lateral"/>
  </flexible_body>

  <output type="speed" link="shaft" axis="1 0 0"/>
  <output type="position" link="case" component="z"/>
  <output type="spin_angle" a="case" b="tip"/>
  <output type="element" element="GB1" quantity="force_magnitude_n"/>
</robot>
