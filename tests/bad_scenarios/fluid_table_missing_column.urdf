<?xml version="1.0"?>
<!-- a fluid-coupling table row without its damping -->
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
  <coupling name="C" type="fluid" parent="drive" child="stern">
    <point speed="0 rad/s" stiffness="2e4" damping="40"/>
    <point speed="100 rad/s" stiffness="5e4"/> <!-- error -->
  </coupling>
</robot>
