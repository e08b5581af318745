<?xml version="1.0"?>
<!-- a gear-coupling attribute on an elastomeric coupling -->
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
  <coupling name="C" type="elastomeric" parent="drive" child="stern" torsional_stiffness="300 N m/deg" backlash="0.1 deg"/> <!-- error -->
</robot>
