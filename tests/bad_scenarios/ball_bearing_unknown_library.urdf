<?xml version="1.0"?>
<!-- a library entry beyond the UUV shaft paper, Table 1 -->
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
  <ball_bearing name="B5" parent="ground" child="drive" library="uuv5"/> <!-- error -->
</robot>
