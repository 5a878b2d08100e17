<?xml version="1.0"?>
<!-- OpenManipulator-X, written by armcap from its robot description.
     Source: ROBOTIS-GIT/open_manipulator, open_manipulator_description/urdf/open_manipulator_x/open_manipulator_x.urdf at commit f2c484590cb2b863f37387a1d48299e03663f354 (Apache License 2.0, expanded from its xacro), copied unchanged as robots/urdf/open_manipulator_x.urdf: joint frames, limits, damping 0.1 N*m*s/rad and the link inertials, which include the servos (link masses 98-143 g against the XM430&apos;s 82 g). Chain world -&gt; end_effector_link (12.6 cm past joint 4, the gripper&apos;s center); the two gripper fingers are held at 0 and ride on link5. Servos: ROBOTIS Dynamixel XM430-W350-T at 12 V on the four arm joints, as the arm is sold (robots/actuators.json, with its sources). The URDF&apos;s effort=&quot;1000&quot; on every joint is a placeholder; the actuators set the limits instead. ROBOTIS states a 500 g payload and a 380 mm reach. Supply: the 12 V, 5 A SMPS the arm ships with (ROBOTIS e-Manual, OpenManipulator-X specifications and package contents). (URDF open_manipulator_x.urdf, chain world -&gt; end_effector_link) -->
<robot name="OpenManipulator-X">
  <link name="base_link"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0.012 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="4.0999999999999996" velocity="4.8171087355043491"/>
    <dynamics damping="0.10000000000000001" friction="0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="-0.00030184869999999998 0.00054043684000000005 0.047433463999999988" rpy="0 0 0"/>
      <mass value="0.098406836999999997"/>
      <inertia ixx="3.4543421999999999e-05" ixy="-1.6031095e-08" ixz="-3.8375154999999999e-07" iyy="3.2689328999999998e-05" iyz="2.8511935e-08" izz="1.8850319999999999e-05"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.059499999999999997" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="4.0999999999999996" velocity="4.8171087355043491"/>
    <dynamics damping="0.10000000000000001" friction="0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.010308393000000001 0.00037743363000000002 0.10170197" rpy="0 0 0"/>
      <mass value="0.13850916999999999"/>
      <inertia ixx="0.00033055380999999999" ixy="-9.7940978000000003e-08" ixz="-3.8505711000000003e-05" iyy="0.00034290447000000001" iyz="-1.5717515999999999e-06" izz="6.0346497999999997e-05"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.024 0 0.128" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.3999999999999999" effort="4.0999999999999996" velocity="4.8171087355043491"/>
    <dynamics damping="0.10000000000000001" friction="0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.090909589999999998 0.00038929816000000001 0.00022413279" rpy="0 0 0"/>
      <mass value="0.13274562000000001"/>
      <inertia ixx="3.0654178000000002e-05" ixy="-1.2764155000000001e-06" ixz="-2.6874417e-07" iyy="0.00024230292" iyz="1.1559549999999999e-08" izz="0.00025155057000000001"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.124 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.97" effort="4.0999999999999996" velocity="4.8171087355043491"/>
    <dynamics damping="0.10000000000000001" friction="0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.044722921671473612 3.6332811709595746e-07 0.0087915001846610441" rpy="0 0 0"/>
      <mass value="0.14527572999999999"/>
      <inertia ixx="8.3909487761952721e-05" ixy="2.7244700219309827e-11" ixz="-3.5654585931791657e-07" iyy="8.0909985075996272e-05" iyz="-6.477574698583465e-12" izz="9.8782132314578948e-05"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="link4"/>
    <child link="tool_link"/>
    <origin xyz="0.126 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool_link"/>
  <!-- For armcap: the actuators, gravity and tip of the robot it was written from. -->
  <armcap><![CDATA[
    {
      "actuators": {
        "joint7": {
          "gear_ratio": 353.5,
          "mass": 0.082,
          "name": "XM430-W350",
          "no_load_speed": 4.817108735504349,
          "source": "ROBOTIS e-Manual XM430-W350-T/R (data file ROBOTIS-GIT/emanual _data/dxl_x_info.yml); performance-graph fit from ROBOTIS forum thread 'Calculation of torque value of XM430-W350-T'. Electrical: stall current 2.3 A at 12 V: ROBOTIS e-Manual XM430-W350 (shared/data/servo_datasheets.json); no no-load current published, so I0 = 0",
          "stall_current": 2.3,
          "stall_torque": 4.1,
          "vendor": "ROBOTIS",
          "voltage": 12.0
        },
        "joint2": {
          "gear_ratio": 353.5,
          "mass": 0.082,
          "name": "XM430-W350",
          "no_load_speed": 4.817108735504349,
          "source": "ROBOTIS e-Manual XM430-W350-T/R (data file ROBOTIS-GIT/emanual _data/dxl_x_info.yml); performance-graph fit from ROBOTIS forum thread 'Calculation of torque value of XM430-W350-T'. Electrical: stall current 2.3 A at 12 V: ROBOTIS e-Manual XM430-W350 (shared/data/servo_datasheets.json); no no-load current published, so I0 = 0",
          "stall_current": 2.3,
          "stall_torque": 4.1,
          "vendor": "ROBOTIS",
          "voltage": 12.0
        },
        "joint3": {
          "gear_ratio": 353.5,
          "mass": 0.082,
          "name": "XM430-W350",
          "no_load_speed": 4.817108735504349,
          "source": "ROBOTIS e-Manual XM430-W350-T/R (data file ROBOTIS-GIT/emanual _data/dxl_x_info.yml); performance-graph fit from ROBOTIS forum thread 'Calculation of torque value of XM430-W350-T'. Electrical: stall current 2.3 A at 12 V: ROBOTIS e-Manual XM430-W350 (shared/data/servo_datasheets.json); no no-load current published, so I0 = 0",
          "stall_current": 2.3,
          "stall_torque": 4.1,
          "vendor": "ROBOTIS",
          "voltage": 12.0
        },
        "joint4": {
          "gear_ratio": 353.5,
          "mass": 0.082,
          "name": "XM430-W350",
          "no_load_speed": 4.817108735504349,
          "source": "ROBOTIS e-Manual XM430-W350-T/R (data file ROBOTIS-GIT/emanual _data/dxl_x_info.yml); performance-graph fit from ROBOTIS forum thread 'Calculation of torque value of XM430-W350-T'. Electrical: stall current 2.3 A at 12 V: ROBOTIS e-Manual XM430-W350 (shared/data/servo_datasheets.json); no no-load current published, so I0 = 0",
          "stall_current": 2.3,
          "stall_torque": 4.1,
          "vendor": "ROBOTIS",
          "voltage": 12.0
        }
      },
      "gravity": [
        0.0,
        0.0,
        -9.81
      ],
      "link_masses_include_actuators": true,
      "schema": "armcap.robot/1",
      "source": "ROBOTIS-GIT/open_manipulator, open_manipulator_description/urdf/open_manipulator_x/open_manipulator_x.urdf at commit f2c484590cb2b863f37387a1d48299e03663f354 (Apache License 2.0, expanded from its xacro), copied unchanged as robots/urdf/open_manipulator_x.urdf: joint frames, limits, damping 0.1 N*m*s/rad and the link inertials, which include the servos (link masses 98-143 g against the XM430's 82 g). Chain world -\u003e end_effector_link (12.6 cm past joint 4, the gripper's center); the two gripper fingers are held at 0 and ride on link5. Servos: ROBOTIS Dynamixel XM430-W350-T at 12 V on the four arm joints, as the arm is sold (robots/actuators.json, with its sources). The URDF's effort=\"1000\" on every joint is a placeholder; the actuators set the limits instead. ROBOTIS states a 500 g payload and a 380 mm reach. Supply: the 12 V, 5 A SMPS the arm ships with (ROBOTIS e-Manual, OpenManipulator-X specifications and package contents). (URDF open_manipulator_x.urdf, chain world -\u003e end_effector_link)",
      "supply": {
        "current_limit": 5.0,
        "regeneration": false,
        "voltage": 12.0
      },
      "tip": "tool_link"
    }
  ]]></armcap>
</robot>
