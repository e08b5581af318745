<?xml version="1.0"?>
<!-- an inner groove radius smaller than the ball radius -->
<robot name="bad">
  <link name="drive">
    <inertial>
      <mass value="1"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="6e-4" iyz="0" izz="6e-4"/>
    </inertial>
  </link>
  <joint name="drive_pose" type="floating">
    <parent link="ground"/>
    <child link="drive"/>
    <origin xyz="0 0 0"/>
  </joint>
  <link name="stern">
    <inertial>
      <mass value="1"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="6e-4" iyz="0" izz="6e-4"/>
    </inertial>
  </link>
  <joint name="stern_pose" type="floating">
    <parent link="ground"/>
    <child link="stern"/>
    <origin xyz="0.02 0 0"/>
  </joint>
  <ball_bearing name="B1" parent="ground" child="drive" pitch_diameter="102.5 mm" ball_count="18" ball_diameter="10.319 mm" inner_groove_radius="5.0 mm" outer_groove_radius="5.37 mm"/> <!-- error -->
</robot>
