<?xml version="1.0"?>
<!-- The reference UUV propulsion shaft (the UUV shaft paper; docs/reference-uuv.md, every number
     from there; src/reference/uuv.rs holds the same model for the TMM/FE studies).

     Frame: X along the shaft line from the drive (motor) end X = 0 towards the stern; SI units.
     Steel: E = 210 GPa, G = 80.8 GPa, 7850 kg/m^3 (assumed in reference-uuv.md).

     Discretisation (an assumption of this file, documented in scenarios/README.md "uuv_shaft"):
     each shaft is a chain of rigid links, one per node, joined by massless quill-shaft beams
     (Timoshenko, torsion included). Nodes sit at every segment end, bearing centre and hub-seat
     end of reference-uuv.md, with the intervals between them split evenly into at most 10 mm.
     A link is the material slice of its shaft halfway to the neighbouring nodes (steel
     cylinders, mass from the geometry), so the lumped masses and polar inertias add up to the
     shafts' exactly. Each coupling hub (steel annulus 90 mm OD x 30 mm, bore 60 mm drive side,
     45 mm stern side) is lumped on its shaft's end node, as in reference-uuv.md.

     Drive shaft D1 85 mm (X 0-0.030), D2 75 mm (0.030-0.122), D3 60 mm (0.122-0.167).
     Stern shaft S1 45 mm (0.187-0.227), S2 65 mm (0.227-0.374), S3 50 mm (0.374-0.404),
     S4 40 mm (0.404-0.434).
     Bearings (the UUV shaft paper, Table 1, deep groove, C0 clearance at mid ISO 5753-1 group N):
     #1 at X = 0.015 (drive), #2 at 0.132 (drive), #3 at 0.222 (stern), #4 at 0.389 (stern);
     outer rings fixed to the rigid shell (ground).
     Flexible coupling: elastomeric 6-DOF spring (the UUV shaft paper, eq. 4-6) between the hub nodes
     X = 0.167 and 0.187, torsion 300 N m/deg (the first column of Table 2), radial 1e6 N/m,
     axial 2e5 N/m, bending 2e3 N m/rad (assumed), no damping, no inertia of its own.
     Speed boundary condition at bearing #1 (paper): a prescribed speed on journal1; for
     vibration it clamps the angle there (reference-uuv.md, "Torsional model"). The speed is 0
     (the state of the impact test about which the model is linearised); torsion does not
     depend on it. No motor or propeller inertia and no gravity (paper). -->
<robot name="uuv_shaft">
  <analysis step="1e-5 s" rho_inf="0.9" end_time="0.2 s" output_interval="1e-4 s"/>
  <link name="drive_00">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
  </link>
  <joint name="drive_00_pose" type="floating"><parent link="ground"/><child link="drive_00"/><origin xyz="0.0 0 0"/></joint>
  <link name="drive_01">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
  </link>
  <joint name="drive_01_pose" type="floating"><parent link="ground"/><child link="drive_01"/><origin xyz="0.0075 0 0"/></joint>
  <link name="journal1">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
  </link>
  <joint name="journal1_pose" type="floating"><parent link="ground"/><child link="journal1"/><origin xyz="0.015 0 0"/></joint>
  <link name="drive_03">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
  </link>
  <joint name="drive_03_pose" type="floating"><parent link="ground"/><child link="drive_03"/><origin xyz="0.0225 0 0"/></joint>
  <link name="drive_04">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0425" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_04_pose" type="floating"><parent link="ground"/><child link="drive_04"/><origin xyz="0.03 0 0"/></joint>
  <link name="drive_05">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_05_pose" type="floating"><parent link="ground"/><child link="drive_05"/><origin xyz="0.0392 0 0"/></joint>
  <link name="drive_06">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_06_pose" type="floating"><parent link="ground"/><child link="drive_06"/><origin xyz="0.0484 0 0"/></joint>
  <link name="drive_07">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_07_pose" type="floating"><parent link="ground"/><child link="drive_07"/><origin xyz="0.0576 0 0"/></joint>
  <link name="drive_08">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_08_pose" type="floating"><parent link="ground"/><child link="drive_08"/><origin xyz="0.0668 0 0"/></joint>
  <link name="drive_09">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_09_pose" type="floating"><parent link="ground"/><child link="drive_09"/><origin xyz="0.076 0 0"/></joint>
  <link name="drive_10">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_10_pose" type="floating"><parent link="ground"/><child link="drive_10"/><origin xyz="0.0852 0 0"/></joint>
  <link name="drive_11">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_11_pose" type="floating"><parent link="ground"/><child link="drive_11"/><origin xyz="0.0944 0 0"/></joint>
  <link name="drive_12">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_12_pose" type="floating"><parent link="ground"/><child link="drive_12"/><origin xyz="0.1036 0 0"/></joint>
  <link name="drive_13">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
  </link>
  <joint name="drive_13_pose" type="floating"><parent link="ground"/><child link="drive_13"/><origin xyz="0.1128 0 0"/></joint>
  <link name="drive_14">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0023 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0375" length="0.0046"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
  </link>
  <joint name="drive_14_pose" type="floating"><parent link="ground"/><child link="drive_14"/><origin xyz="0.122 0 0"/></joint>
  <link name="journal2">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.00125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.0025"/></geometry></collision>
  </link>
  <joint name="journal2_pose" type="floating"><parent link="ground"/><child link="journal2"/><origin xyz="0.132 0 0"/></joint>
  <link name="drive_16">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.0025"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
  </link>
  <joint name="drive_16_pose" type="floating"><parent link="ground"/><child link="drive_16"/><origin xyz="0.137 0 0"/></joint>
  <link name="drive_17">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
  </link>
  <joint name="drive_17_pose" type="floating"><parent link="ground"/><child link="drive_17"/><origin xyz="0.147 0 0"/></joint>
  <link name="drive_18">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
  </link>
  <joint name="drive_18_pose" type="floating"><parent link="ground"/><child link="drive_18"/><origin xyz="0.157 0 0"/></joint>
  <link name="drive_hub">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.005"/></geometry></collision>
    <collision name="hub"><origin rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.03" inner_radius="0.03"/></geometry></collision>
  </link>
  <joint name="drive_hub_pose" type="floating"><parent link="ground"/><child link="drive_hub"/><origin xyz="0.167 0 0"/></joint>
  <link name="stern_hub">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.005"/></geometry></collision>
    <collision name="hub"><origin rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.03" inner_radius="0.0225"/></geometry></collision>
  </link>
  <joint name="stern_hub_pose" type="floating"><parent link="ground"/><child link="stern_hub"/><origin xyz="0.187 0 0"/></joint>
  <link name="stern_01">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.005"/></geometry></collision>
  </link>
  <joint name="stern_01_pose" type="floating"><parent link="ground"/><child link="stern_01"/><origin xyz="0.197 0 0"/></joint>
  <link name="stern_02">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.005"/></geometry></collision>
  </link>
  <joint name="stern_02_pose" type="floating"><parent link="ground"/><child link="stern_02"/><origin xyz="0.207 0 0"/></joint>
  <link name="stern_03">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.00125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.0025"/></geometry></collision>
  </link>
  <joint name="stern_03_pose" type="floating"><parent link="ground"/><child link="stern_03"/><origin xyz="0.217 0 0"/></joint>
  <link name="journal3">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.0025"/></geometry></collision>
    <collision><origin xyz="0.00125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.0025"/></geometry></collision>
  </link>
  <joint name="journal3_pose" type="floating"><parent link="ground"/><child link="journal3"/><origin xyz="0.222 0 0"/></joint>
  <link name="stern_05">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0225" length="0.0025"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_05_pose" type="floating"><parent link="ground"/><child link="stern_05"/><origin xyz="0.227 0 0"/></joint>
  <link name="stern_06">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_06_pose" type="floating"><parent link="ground"/><child link="stern_06"/><origin xyz="0.2368 0 0"/></joint>
  <link name="stern_07">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_07_pose" type="floating"><parent link="ground"/><child link="stern_07"/><origin xyz="0.2466 0 0"/></joint>
  <link name="stern_08">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_08_pose" type="floating"><parent link="ground"/><child link="stern_08"/><origin xyz="0.2564 0 0"/></joint>
  <link name="stern_09">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_09_pose" type="floating"><parent link="ground"/><child link="stern_09"/><origin xyz="0.2662 0 0"/></joint>
  <link name="stern_10">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_10_pose" type="floating"><parent link="ground"/><child link="stern_10"/><origin xyz="0.276 0 0"/></joint>
  <link name="stern_11">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_11_pose" type="floating"><parent link="ground"/><child link="stern_11"/><origin xyz="0.2858 0 0"/></joint>
  <link name="stern_12">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_12_pose" type="floating"><parent link="ground"/><child link="stern_12"/><origin xyz="0.2956 0 0"/></joint>
  <link name="stern_13">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_13_pose" type="floating"><parent link="ground"/><child link="stern_13"/><origin xyz="0.3054 0 0"/></joint>
  <link name="stern_14">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_14_pose" type="floating"><parent link="ground"/><child link="stern_14"/><origin xyz="0.3152 0 0"/></joint>
  <link name="stern_15">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_15_pose" type="floating"><parent link="ground"/><child link="stern_15"/><origin xyz="0.325 0 0"/></joint>
  <link name="stern_16">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_16_pose" type="floating"><parent link="ground"/><child link="stern_16"/><origin xyz="0.3348 0 0"/></joint>
  <link name="stern_17">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_17_pose" type="floating"><parent link="ground"/><child link="stern_17"/><origin xyz="0.3446 0 0"/></joint>
  <link name="stern_18">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_18_pose" type="floating"><parent link="ground"/><child link="stern_18"/><origin xyz="0.3544 0 0"/></joint>
  <link name="stern_19">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
  </link>
  <joint name="stern_19_pose" type="floating"><parent link="ground"/><child link="stern_19"/><origin xyz="0.3642 0 0"/></joint>
  <link name="stern_20">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.00245 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.0325" length="0.0049"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
  </link>
  <joint name="stern_20_pose" type="floating"><parent link="ground"/><child link="stern_20"/><origin xyz="0.374 0 0"/></joint>
  <link name="stern_21">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
  </link>
  <joint name="stern_21_pose" type="floating"><parent link="ground"/><child link="stern_21"/><origin xyz="0.3815 0 0"/></joint>
  <link name="journal4">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
  </link>
  <joint name="journal4_pose" type="floating"><parent link="ground"/><child link="journal4"/><origin xyz="0.389 0 0"/></joint>
  <link name="stern_23">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
  </link>
  <joint name="stern_23_pose" type="floating"><parent link="ground"/><child link="stern_23"/><origin xyz="0.3965 0 0"/></joint>
  <link name="stern_24">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.001875 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.025" length="0.00375"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.005"/></geometry></collision>
  </link>
  <joint name="stern_24_pose" type="floating"><parent link="ground"/><child link="stern_24"/><origin xyz="0.404 0 0"/></joint>
  <link name="stern_25">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.005"/></geometry></collision>
  </link>
  <joint name="stern_25_pose" type="floating"><parent link="ground"/><child link="stern_25"/><origin xyz="0.414 0 0"/></joint>
  <link name="stern_26">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.005"/></geometry></collision>
    <collision><origin xyz="0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.005"/></geometry></collision>
  </link>
  <joint name="stern_26_pose" type="floating"><parent link="ground"/><child link="stern_26"/><origin xyz="0.424 0 0"/></joint>
  <link name="stern_end">
    <density value="7850 kg/m^3"/>
    <collision><origin xyz="-0.0025 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.005"/></geometry></collision>
  </link>
  <joint name="stern_end_pose" type="floating"><parent link="ground"/><child link="stern_end"/><origin xyz="0.434 0 0"/></joint>
  <quill_shaft name="drive_beam00" parent="drive_00" child="drive_01" length="0.0075 m" outer_diameter="85.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam01" parent="drive_01" child="journal1" length="0.0075 m" outer_diameter="85.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam02" parent="journal1" child="drive_03" length="0.0075 m" outer_diameter="85.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam03" parent="drive_03" child="drive_04" length="0.0075 m" outer_diameter="85.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam04" parent="drive_04" child="drive_05" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam05" parent="drive_05" child="drive_06" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam06" parent="drive_06" child="drive_07" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam07" parent="drive_07" child="drive_08" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam08" parent="drive_08" child="drive_09" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam09" parent="drive_09" child="drive_10" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam10" parent="drive_10" child="drive_11" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam11" parent="drive_11" child="drive_12" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam12" parent="drive_12" child="drive_13" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam13" parent="drive_13" child="drive_14" length="0.0092 m" outer_diameter="75.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam14" parent="drive_14" child="journal2" length="0.01 m" outer_diameter="60.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam15" parent="journal2" child="drive_16" length="0.005 m" outer_diameter="60.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam16" parent="drive_16" child="drive_17" length="0.01 m" outer_diameter="60.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam17" parent="drive_17" child="drive_18" length="0.01 m" outer_diameter="60.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="drive_beam18" parent="drive_18" child="drive_hub" length="0.01 m" outer_diameter="60.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam00" parent="stern_hub" child="stern_01" length="0.01 m" outer_diameter="45.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam01" parent="stern_01" child="stern_02" length="0.01 m" outer_diameter="45.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam02" parent="stern_02" child="stern_03" length="0.01 m" outer_diameter="45.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam03" parent="stern_03" child="journal3" length="0.005 m" outer_diameter="45.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam04" parent="journal3" child="stern_05" length="0.005 m" outer_diameter="45.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam05" parent="stern_05" child="stern_06" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam06" parent="stern_06" child="stern_07" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam07" parent="stern_07" child="stern_08" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam08" parent="stern_08" child="stern_09" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam09" parent="stern_09" child="stern_10" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam10" parent="stern_10" child="stern_11" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam11" parent="stern_11" child="stern_12" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam12" parent="stern_12" child="stern_13" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam13" parent="stern_13" child="stern_14" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam14" parent="stern_14" child="stern_15" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam15" parent="stern_15" child="stern_16" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam16" parent="stern_16" child="stern_17" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam17" parent="stern_17" child="stern_18" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam18" parent="stern_18" child="stern_19" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam19" parent="stern_19" child="stern_20" length="0.0098 m" outer_diameter="65.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam20" parent="stern_20" child="stern_21" length="0.0075 m" outer_diameter="50.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam21" parent="stern_21" child="journal4" length="0.0075 m" outer_diameter="50.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam22" parent="journal4" child="stern_23" length="0.0075 m" outer_diameter="50.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam23" parent="stern_23" child="stern_24" length="0.0075 m" outer_diameter="50.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam24" parent="stern_24" child="stern_25" length="0.01 m" outer_diameter="40.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam25" parent="stern_25" child="stern_26" length="0.01 m" outer_diameter="40.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <quill_shaft name="stern_beam26" parent="stern_26" child="stern_end" length="0.01 m" outer_diameter="40.0 mm" youngs_modulus="210 GPa" shear_modulus="80.8 GPa" density="7850 kg/m^3"/>
  <coupling name="coupling" type="elastomeric" parent="drive_hub" child="stern_hub"
            torsional_stiffness="300 N m/deg" radial_stiffness="1e6 N/m" axial_stiffness="2e5 N/m"
            bending_stiffness="2e3 N m/rad">
    <origin xyz="0.01 0 0"/>
  </coupling>
  <ball_bearing name="bearing1" parent="ground" child="journal1" library="uuv1"><origin xyz="0.015 0 0"/></ball_bearing>
  <ball_bearing name="bearing2" parent="ground" child="journal2" library="uuv2"><origin xyz="0.132 0 0"/></ball_bearing>
  <ball_bearing name="bearing3" parent="ground" child="journal3" library="uuv3"><origin xyz="0.222 0 0"/></ball_bearing>
  <ball_bearing name="bearing4" parent="ground" child="journal4" library="uuv4"><origin xyz="0.389 0 0"/></ball_bearing>
  <prescribed_speed name="motor" child="journal1" speed="0 rpm"><origin xyz="0.015 0 0"/></prescribed_speed>
  <output type="element" element="coupling" quantity="twist_rad"/>
</robot>
