<?xml version="1.0"?>
<!-- command fuzzer finding: a flexible body whose interface is to ground (a clamped-free
     steel beam, 2 m, 50 mm, a 5 kg tip disk). `tmm` of the line and `align` panicked
     (exit 101) at `expect("validated reference")` in src/analyses/tmm/from_spec/line.rs. Now the torsional
     chain holds the angle at the clamp: first mode 216.66 Hz, the closed form of a
     clamped shaft with a tip inertia (beta tan beta = J_shaft / J_tip, beta = 0.849,
     f = beta sqrt(G / rho) / (2 pi L)). Bending and alignment clamp the line there
     (deflection and slope held): first bending mode 7.0245 Hz; the clamp carries the
     whole weight, 351.46 N. -->
<robot name="clamped_free_beam">
  <analysis step="1e-4" rho_inf="0.9" end_time="0.002" output_interval="0"/>
  <link name="tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="free_tip" type="floating">
    <parent link="ground"/>
    <child link="tip"/>
    <origin xyz="2 0 0" rpy="0 0 0"/>
  </joint>
  <flexible_body name="beam" modes="4" modal_damping="0.02">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <segment x_start="0" x_end="2" outer_diameter="0.05" inner_diameter="0" youngs_modulus="210e9" shear_modulus="80.8e9" density="7850" max_element_length="0.1"/>
    <interface name="clamp" station="0" link="ground" connection="fixed"/>
    <interface name="tip_flange" station="2" link="tip" connection="fixed"/>
  </flexible_body>
</robot>
