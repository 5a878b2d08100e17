<?xml version="1.0"?>
<robot name="SainSmart S5 (BRCD)">
  <link name="base_link"/>
  <joint name="waist" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0.92182510000000006" velocity="6.1599855952741036"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.082659999999999997"/>
      <inertia ixx="2.0000000000000002e-05" ixy="0" ixz="0" iyy="3.0000000000000001e-05" iyz="-6.1232339957367652e-22" izz="2.0000000000000002e-05"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.1415926535897931" effort="1.7651970000000001" velocity="6.5449846949787354"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.051499999999999997 0 0" rpy="0 0 0"/>
      <mass value="0.0533"/>
      <inertia ixx="8.0000000000000007e-05" ixy="0" ixz="0" iyy="3.0000000000000001e-05" iyz="0" izz="5.0000000000000002e-05"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.105 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.1415926535897931" effort="0.92182510000000006" velocity="6.1599855952741036"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 -0.019900000000000001 1.2185235651516166e-18" rpy="0 0 0"/>
      <mass value="0.15858"/>
      <inertia ixx="6.0000000000000002e-05" ixy="0" ixz="0" iyy="9.0000000000000006e-05" iyz="1.2246467991473527e-21" izz="0.00011"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0.92182510000000006" velocity="6.1599855952741036"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.095600000000000018" rpy="0 0 0"/>
      <mass value="0.1298"/>
      <inertia ixx="8.0000000000000007e-05" ixy="0" ixz="0" iyy="0.00018000000000000001" iyz="0" izz="0.00014999999999999999"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="link4"/>
    <child link="tool_link"/>
    <origin xyz="0 0 0.17000000000000001" rpy="0 0 0"/>
  </joint>
  <link name="tool_link"/>
  <!-- For armcap: the actuators, gravity and tip of the robot it was written from. -->
  <armcap><![CDATA[
    {
      "actuators": {
        "elbow": {
          "gear_ratio": 1.0,
          "mass": 0.055,
          "name": "MG996R@4.8V",
          "no_load_speed": 6.159985595274104,
          "source": "TowerPro MG996R datasheet text (Electronicos Caldas 'MG996R High Torque Metal Gear Dual Ball Bearing Servo', reproduced in several public repos); TowerPro product page towerpro.com.tw/product/mg996r (9.4 kgf.cm @4.8V). Electrical: no stall current published at 4.8 V: 2.5 A at 6 V scaled by 4.8/6 (a fixed winding resistance, R = 6 V / 2.5 A); no no-load current published, so I0 = 0",
          "stall_current": 2.0,
          "stall_torque": 0.9218251000000001,
          "vendor": "TowerPro",
          "voltage": 4.8
        },
        "shoulder": {
          "gear_ratio": 275.0,
          "mass": 0.06,
          "name": "DS3218@5V",
          "no_load_speed": 6.544984694978735,
          "source": "DSSERVO DS3218 product datasheet (dsservo.com down.asp?id=22) as summarized in public repos (18 / 21.5 kgf.cm, 1.8 / 2.2 A stall, 40x20x40.5 mm, 60 g, gear ratio 275); speed 0.16 / 0.14 s/60deg from DS3218MG listing text. Electrical: stall current 1.8 A at 5 V: DSSERVO DS3218 datasheet (shared/data/servo_datasheets.json); no no-load or idle current published, so I0 = 0",
          "stall_current": 1.8,
          "stall_torque": 1.7651970000000001,
          "vendor": "DSSERVO",
          "voltage": 5.0
        },
        "waist": {
          "gear_ratio": 1.0,
          "mass": 0.055,
          "name": "MG996R@4.8V",
          "no_load_speed": 6.159985595274104,
          "source": "TowerPro MG996R datasheet text (Electronicos Caldas 'MG996R High Torque Metal Gear Dual Ball Bearing Servo', reproduced in several public repos); TowerPro product page towerpro.com.tw/product/mg996r (9.4 kgf.cm @4.8V). Electrical: no stall current published at 4.8 V: 2.5 A at 6 V scaled by 4.8/6 (a fixed winding resistance, R = 6 V / 2.5 A); no no-load current published, so I0 = 0",
          "stall_current": 2.0,
          "stall_torque": 0.9218251000000001,
          "vendor": "TowerPro",
          "voltage": 4.8
        },
        "wrist": {
          "gear_ratio": 1.0,
          "mass": 0.055,
          "name": "MG996R@4.8V",
          "no_load_speed": 6.159985595274104,
          "source": "TowerPro MG996R datasheet text (Electronicos Caldas 'MG996R High Torque Metal Gear Dual Ball Bearing Servo', reproduced in several public repos); TowerPro product page towerpro.com.tw/product/mg996r (9.4 kgf.cm @4.8V). Electrical: no stall current published at 4.8 V: 2.5 A at 6 V scaled by 4.8/6 (a fixed winding resistance, R = 6 V / 2.5 A); no no-load current published, so I0 = 0",
          "stall_current": 2.0,
          "stall_torque": 0.9218251000000001,
          "vendor": "TowerPro",
          "voltage": 4.8
        }
      },
      "gravity": [
        0.0,
        0.0,
        -9.81
      ],
      "link_masses_include_actuators": true,
      "schema": "armcap.robot/1",
      "source": "Cardoso, Fernandez, Marrero-Osorio, Guardado, 'Modelos cinematico y dinamico de un robot de cuatro grados de libertad' (seed 001). Geometry: the 4-joint DH Table 1 (a2 = 10.5 cm, d4 = 17 cm, alpha1 = alpha3 = 90 deg), standard DH, frame i at the distal end of link i. Decision on the two DH tables: Table 2 (the 3-joint simplification used for Example 1 and Tables 3 and 5) measures theta3 from the straightened arm, Table 1 from the perpendicular, so theta3(Table 1) = theta3(Table 2) + 90 deg; this file uses the Table 1 convention, as do the Jacobian (35), singularity condition (44), dynamics (61)-(63) and Table 8; Table 2 angles are converted by adding 90 deg to joint 3. Joint 4 (d4 along z3) rolls the forearm and does not move the tool point. Masses, principal inertias (in each DH frame's axes, about the center of mass: the (61) d11 term I1y + I2x s2^2 + I2y c2^2 fixes the axes) and the joint-to-CoM distances l come from Table 7; the centers of mass follow from the gravity vector (63): link 2 at l2 = 0.0515 m from joint 2 along x2, i.e. com = (l2 - a2, 0, 0) in frame 2; link 3 at l3 = 0.0199 m along z3 from joint 3; link 4 at l4 = 0.0956 m along z3 from joint 4, i.e. com = (0, 0, l4 - d4) in frame 4. Actuators (section 3.5): DS3218 on the shoulder, MG996R on the others, fed by the platform's 5 V supply, hence the 4.8 V / 5 V datasheet points (robots/actuators.json). Check of Table 8's torque limits: the paper uses 15 kgf*cm for the DS3218, below its datasheet 18 kgf*cm at 5 V (21.5 at 6.8 V), and 11 kgf*cm for the MG996R, its 6 V datasheet figure, above the 9.4 kgf*cm it gives at 4.8 V; the Table 8 tasks carry the paper's figures. Joint ranges are not given in the paper: 180 deg of servo travel placed so that Tables 3, 5 and 8 lie inside (an assumption). Velocity limits are the servos' no-load speeds at 4.8 V / 5 V.",
      "tip": "tool_link"
    }
  ]]></armcap>
</robot>
