<?xml version="1.0"?>
<!-- command fuzzer finding (seed 12, model 848), rewritten by hand: the hard-mounted
     train's shaft line stretched to twice its length (218 m) with its diameters scaled by
     0.104 (62.4 / 26 mm), the propeller (30 t) hung on its aft end and a 22 t gear body on
     its forward flange. bending `tmm FILE` of the line took 24.7 s: the
     first-modes search began at a 100 Hz band that holds 179 bending modes, and the FE
     cross-check counted all of them. -->
<robot name="long_thin_line">
  <analysis step="1e-3" rho_inf="0.9" end_time="0.02" output_interval="0"/>
  <link name="gear">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="22000"/>
      <inertia ixx="40000" ixy="0" ixz="0" iyy="22000" iyz="0" izz="22000"/>
    </inertial>
  </link>
  <joint name="gear_free" type="floating">
    <parent link="ground"/>
    <child link="gear"/>
    <origin xyz="-1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="propeller">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="30000"/>
      <inertia ixx="95000" ixy="0" ixz="0" iyy="50000" iyz="0" izz="50000"/>
    </inertial>
  </link>
  <joint name="propeller_free" type="floating">
    <parent link="ground"/>
    <child link="propeller"/>
    <origin xyz="-219 0 0" rpy="0 0 0"/>
  </joint>
  <flexible_body name="shaft_line" modes="6" modal_damping="0.02">
    <origin xyz="-1 0 0" rpy="0 0 3.141592653589793"/>
    <segment x_start="0" x_end="218" outer_diameter="0.0624" inner_diameter="0.026" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" max_element_length="0.25"/>
    <interface name="flange" station="0" link="gear" connection="fixed"/>
    <interface name="propeller_flange" station="218" link="propeller" connection="fixed"/>
    <support name="TB" station="4" type="lateral"/>
    <support name="B1" station="22" type="lateral"/>
    <support name="B2" station="42" type="lateral"/>
    <support name="B3" station="64" type="lateral"/>
    <support name="B4" station="85" type="lateral"/>
    <support name="B5" station="107" type="lateral"/>
    <support name="B6" station="128" type="lateral"/>
    <support name="B7" station="150" type="lateral"/>
    <support name="B8" station="170" type="lateral"/>
    <support name="B9" station="192" type="lateral"/>
    <support name="B10" station="213" type="lateral"/>
  </flexible_body>
</robot>
