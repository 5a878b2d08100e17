<!-- SO-101 follower arm, written by armcap from its robot description.
     Source: TheRobotStudio SO-ARM100, Simulation/SO101/so101_new_calib.urdf at commit fda892cba81032c46c40976a48c9ceadbf40a9ca (Apache License 2.0, generated from the Onshape CAD by onshape-to-robot), copied unchanged as robots/urdf/so101_new_calib.urdf: joint frames, limits and the CAD&apos;s link inertials, which include the servos (each link&apos;s parts list names its sts3215 body). Chain base_link -&gt; gripper_frame_link (the gripper&apos;s center, a fixed frame on gripper_link); the jaw joint &apos;gripper&apos; is held closed (0 deg) and its jaw rides on the wrist roll link. Servos: Feetech STS3215-C001 at 7.4 V on all five joints, as the kit ships (robots/actuators.json, with its sources). The URDF&apos;s effort=&quot;10&quot; on every joint is a placeholder, about five times the servo&apos;s 19.5 kgf*cm (1.912 N*m) stall torque (10/1.912 = 5.2); the actuators set the limits instead. (URDF so101_new_calib.urdf, chain base_link -&gt; gripper_frame_link) -->
<mujoco model="SO-101 follower arm">
  <compiler angle="radian" autolimits="true"/>
  <option gravity="0 0 -9.8100000000000005"/>
  <!-- armcap overlay: the actuators, supply and tip of the robot it was written from.
    {
      "actuators": {
        "elbow_flex": {
          "armature": 0.02840336348682085,
          "friction": {
            "R": 2.6761663274455603,
            "friction_base": 0.05239296084748866,
            "friction_viscous": 0.05908515565091076,
            "kt": 1.21164135295077,
            "model": "m1",
            "source": "bam/feetech_sts3215_7_4V/m1.json"
          },
          "gear_ratio": 345.0,
          "mass": 0.055,
          "name": "STS3215-C001",
          "no_load_current": 0.15,
          "no_load_speed": 5.455899241734274,
          "rated_torque": 0.4903325,
          "resolution": 0.0015339807878856412,
          "source": "Feetech rep in roboninecom/SO-ARM100-101-Parallel-Gripper issue #5 (stall 19.5 kgf.cm, rated 5 kgf.cm, 1:345); DFRobot SER0069 'ST3215 Serial Bus Servo 19.5kg.cm 7.4V' listing (Little Bird Electronics) for speeds; TheRobotStudio/SO-ARM100 README footnote (16.5 kgf.cm @6V). Electrical: no-load current 150 mA at 7.4 V: DFRobot SER0069 (ST3215, 19.5 kg*cm, 7.4 V) listing, 'No-load current: 130mA@6V;150mA@7.4V'; no stall current published for the 7.4 V C001: 7.4 V over the winding resistance R = 2.68 ohm identified by Rhoban (bam, params/feetech_sts3215_7_4V/m1.json, quoted in shared/data/servo_datasheets.json), 2.76 A. Armature (the rotor and gears at the output): identified by Rhoban, bam params/feetech_sts3215_7_4V/m1.json at commit 1b5a1ce (Apache-2.0), \"armature\": 0.02840336348682085. Gearbox friction: the same file (BAM's model m1, Coulomb 0.0524 N.m and viscous 0.0591 N.m.s/rad at the output, identified on a pendulum bench), bundled unchanged as robots/bam/feetech_sts3215_7_4V/m1.json; BAM publishes no load-dependent model (m3-m6) for the STS3215 Resolution: 4096 steps a turn, its 12-bit magnetic encoder (huggingface/lerobot, the Feetech bus's MODEL_RESOLUTION table: \"sts3215\": 4096), so 2*pi/4096 rad.",
          "stall_current": 2.76,
          "stall_torque": 1.91229675,
          "vendor": "Feetech",
          "voltage": 7.4
        },
        "shoulder_lift": {
          "armature": 0.02840336348682085,
          "friction": {
            "R": 2.6761663274455603,
            "friction_base": 0.05239296084748866,
            "friction_viscous": 0.05908515565091076,
            "kt": 1.21164135295077,
            "model": "m1",
            "source": "bam/feetech_sts3215_7_4V/m1.json"
          },
          "gear_ratio": 345.0,
          "mass": 0.055,
          "name": "STS3215-C001",
          "no_load_current": 0.15,
          "no_load_speed": 5.455899241734274,
          "rated_torque": 0.4903325,
          "resolution": 0.0015339807878856412,
          "source": "Feetech rep in roboninecom/SO-ARM100-101-Parallel-Gripper issue #5 (stall 19.5 kgf.cm, rated 5 kgf.cm, 1:345); DFRobot SER0069 'ST3215 Serial Bus Servo 19.5kg.cm 7.4V' listing (Little Bird Electronics) for speeds; TheRobotStudio/SO-ARM100 README footnote (16.5 kgf.cm @6V). Electrical: no-load current 150 mA at 7.4 V: DFRobot SER0069 (ST3215, 19.5 kg*cm, 7.4 V) listing, 'No-load current: 130mA@6V;150mA@7.4V'; no stall current published for the 7.4 V C001: 7.4 V over the winding resistance R = 2.68 ohm identified by Rhoban (bam, params/feetech_sts3215_7_4V/m1.json, quoted in shared/data/servo_datasheets.json), 2.76 A. Armature (the rotor and gears at the output): identified by Rhoban, bam params/feetech_sts3215_7_4V/m1.json at commit 1b5a1ce (Apache-2.0), \"armature\": 0.02840336348682085. Gearbox friction: the same file (BAM's model m1, Coulomb 0.0524 N.m and viscous 0.0591 N.m.s/rad at the output, identified on a pendulum bench), bundled unchanged as robots/bam/feetech_sts3215_7_4V/m1.json; BAM publishes no load-dependent model (m3-m6) for the STS3215 Resolution: 4096 steps a turn, its 12-bit magnetic encoder (huggingface/lerobot, the Feetech bus's MODEL_RESOLUTION table: \"sts3215\": 4096), so 2*pi/4096 rad.",
          "stall_current": 2.76,
          "stall_torque": 1.91229675,
          "vendor": "Feetech",
          "voltage": 7.4
        },
        "shoulder_pan": {
          "armature": 0.02840336348682085,
          "friction": {
            "R": 2.6761663274455603,
            "friction_base": 0.05239296084748866,
            "friction_viscous": 0.05908515565091076,
            "kt": 1.21164135295077,
            "model": "m1",
            "source": "bam/feetech_sts3215_7_4V/m1.json"
          },
          "gear_ratio": 345.0,
          "mass": 0.055,
          "name": "STS3215-C001",
          "no_load_current": 0.15,
          "no_load_speed": 5.455899241734274,
          "rated_torque": 0.4903325,
          "resolution": 0.0015339807878856412,
          "source": "Feetech rep in roboninecom/SO-ARM100-101-Parallel-Gripper issue #5 (stall 19.5 kgf.cm, rated 5 kgf.cm, 1:345); DFRobot SER0069 'ST3215 Serial Bus Servo 19.5kg.cm 7.4V' listing (Little Bird Electronics) for speeds; TheRobotStudio/SO-ARM100 README footnote (16.5 kgf.cm @6V). Electrical: no-load current 150 mA at 7.4 V: DFRobot SER0069 (ST3215, 19.5 kg*cm, 7.4 V) listing, 'No-load current: 130mA@6V;150mA@7.4V'; no stall current published for the 7.4 V C001: 7.4 V over the winding resistance R = 2.68 ohm identified by Rhoban (bam, params/feetech_sts3215_7_4V/m1.json, quoted in shared/data/servo_datasheets.json), 2.76 A. Armature (the rotor and gears at the output): identified by Rhoban, bam params/feetech_sts3215_7_4V/m1.json at commit 1b5a1ce (Apache-2.0), \"armature\": 0.02840336348682085. Gearbox friction: the same file (BAM's model m1, Coulomb 0.0524 N.m and viscous 0.0591 N.m.s/rad at the output, identified on a pendulum bench), bundled unchanged as robots/bam/feetech_sts3215_7_4V/m1.json; BAM publishes no load-dependent model (m3-m6) for the STS3215 Resolution: 4096 steps a turn, its 12-bit magnetic encoder (huggingface/lerobot, the Feetech bus's MODEL_RESOLUTION table: \"sts3215\": 4096), so 2*pi/4096 rad.",
          "stall_current": 2.76,
          "stall_torque": 1.91229675,
          "vendor": "Feetech",
          "voltage": 7.4
        },
        "wrist_flex": {
          "armature": 0.02840336348682085,
          "friction": {
            "R": 2.6761663274455603,
            "friction_base": 0.05239296084748866,
            "friction_viscous": 0.05908515565091076,
            "kt": 1.21164135295077,
            "model": "m1",
            "source": "bam/feetech_sts3215_7_4V/m1.json"
          },
          "gear_ratio": 345.0,
          "mass": 0.055,
          "name": "STS3215-C001",
          "no_load_current": 0.15,
          "no_load_speed": 5.455899241734274,
          "rated_torque": 0.4903325,
          "resolution": 0.0015339807878856412,
          "source": "Feetech rep in roboninecom/SO-ARM100-101-Parallel-Gripper issue #5 (stall 19.5 kgf.cm, rated 5 kgf.cm, 1:345); DFRobot SER0069 'ST3215 Serial Bus Servo 19.5kg.cm 7.4V' listing (Little Bird Electronics) for speeds; TheRobotStudio/SO-ARM100 README footnote (16.5 kgf.cm @6V). Electrical: no-load current 150 mA at 7.4 V: DFRobot SER0069 (ST3215, 19.5 kg*cm, 7.4 V) listing, 'No-load current: 130mA@6V;150mA@7.4V'; no stall current published for the 7.4 V C001: 7.4 V over the winding resistance R = 2.68 ohm identified by Rhoban (bam, params/feetech_sts3215_7_4V/m1.json, quoted in shared/data/servo_datasheets.json), 2.76 A. Armature (the rotor and gears at the output): identified by Rhoban, bam params/feetech_sts3215_7_4V/m1.json at commit 1b5a1ce (Apache-2.0), \"armature\": 0.02840336348682085. Gearbox friction: the same file (BAM's model m1, Coulomb 0.0524 N.m and viscous 0.0591 N.m.s/rad at the output, identified on a pendulum bench), bundled unchanged as robots/bam/feetech_sts3215_7_4V/m1.json; BAM publishes no load-dependent model (m3-m6) for the STS3215 Resolution: 4096 steps a turn, its 12-bit magnetic encoder (huggingface/lerobot, the Feetech bus's MODEL_RESOLUTION table: \"sts3215\": 4096), so 2*pi/4096 rad.",
          "stall_current": 2.76,
          "stall_torque": 1.91229675,
          "vendor": "Feetech",
          "voltage": 7.4
        },
        "wrist_roll": {
          "armature": 0.02840336348682085,
          "friction": {
            "R": 2.6761663274455603,
            "friction_base": 0.05239296084748866,
            "friction_viscous": 0.05908515565091076,
            "kt": 1.21164135295077,
            "model": "m1",
            "source": "bam/feetech_sts3215_7_4V/m1.json"
          },
          "gear_ratio": 345.0,
          "mass": 0.055,
          "name": "STS3215-C001",
          "no_load_current": 0.15,
          "no_load_speed": 5.455899241734274,
          "rated_torque": 0.4903325,
          "resolution": 0.0015339807878856412,
          "source": "Feetech rep in roboninecom/SO-ARM100-101-Parallel-Gripper issue #5 (stall 19.5 kgf.cm, rated 5 kgf.cm, 1:345); DFRobot SER0069 'ST3215 Serial Bus Servo 19.5kg.cm 7.4V' listing (Little Bird Electronics) for speeds; TheRobotStudio/SO-ARM100 README footnote (16.5 kgf.cm @6V). Electrical: no-load current 150 mA at 7.4 V: DFRobot SER0069 (ST3215, 19.5 kg*cm, 7.4 V) listing, 'No-load current: 130mA@6V;150mA@7.4V'; no stall current published for the 7.4 V C001: 7.4 V over the winding resistance R = 2.68 ohm identified by Rhoban (bam, params/feetech_sts3215_7_4V/m1.json, quoted in shared/data/servo_datasheets.json), 2.76 A. Armature (the rotor and gears at the output): identified by Rhoban, bam params/feetech_sts3215_7_4V/m1.json at commit 1b5a1ce (Apache-2.0), \"armature\": 0.02840336348682085. Gearbox friction: the same file (BAM's model m1, Coulomb 0.0524 N.m and viscous 0.0591 N.m.s/rad at the output, identified on a pendulum bench), bundled unchanged as robots/bam/feetech_sts3215_7_4V/m1.json; BAM publishes no load-dependent model (m3-m6) for the STS3215 Resolution: 4096 steps a turn, its 12-bit magnetic encoder (huggingface/lerobot, the Feetech bus's MODEL_RESOLUTION table: \"sts3215\": 4096), so 2*pi/4096 rad.",
          "stall_current": 2.76,
          "stall_torque": 1.91229675,
          "vendor": "Feetech",
          "voltage": 7.4
        }
      },
      "claims": {
        "payload": {
          "source": "TheRobotStudio/SO-ARM100 issue #56, pkooij (TheRobotStudio), 2025-04-22: \"The 7.4V arm lifts around 200g roughly, and the 12V 300 gram. But it is depending on the orientation of the robot.\"",
          "value": "200 g"
        }
      },
      "gravity": [
        0.0,
        0.0,
        -9.81
      ],
      "link_masses_include_actuators": true,
      "schema": "armcap.robot/1",
      "source": "TheRobotStudio SO-ARM100, Simulation/SO101/so101_new_calib.urdf at commit fda892cba81032c46c40976a48c9ceadbf40a9ca (Apache License 2.0, generated from the Onshape CAD by onshape-to-robot), copied unchanged as robots/urdf/so101_new_calib.urdf: joint frames, limits and the CAD's link inertials, which include the servos (each link's parts list names its sts3215 body). Chain base_link -> gripper_frame_link (the gripper's center, a fixed frame on gripper_link); the jaw joint 'gripper' is held closed (0 deg) and its jaw rides on the wrist roll link. Servos: Feetech STS3215-C001 at 7.4 V on all five joints, as the kit ships (robots/actuators.json, with its sources). The URDF's effort=\"10\" on every joint is a placeholder, about five times the servo's 19.5 kgf*cm (1.912 N*m) stall torque (10/1.912 = 5.2); the actuators set the limits instead. (URDF so101_new_calib.urdf, chain base_link -> gripper_frame_link)",
      "tip": "tool"
    }
  -->
  <worldbody>
    <body name="link1" pos="0.038835300000000003 -8.9765700000000002e-09 0.062399999999999997" quat="-1.760363785199545e-12 -1.326794896676365e-06 0.99999999999823963 1.326794896676365e-06">
      <inertial pos="-0.0307604 -1.66727e-05 -0.0252713" quat="-0.0082792567945273576 -0.70014614426206889 -0.010394466076591703 0.71387588953323755" mass="0.100006" diaginertia="2.395523983503066e-05 8.1038808942599774e-05 8.3783551222369569e-05"/>
      <!-- armature: STS3215-C001's output inertia -->
      <joint name="shoulder_pan" type="hinge" axis="0 0 1" range="-1.9198599999999999 1.9198599999999999" armature="0.028403363486820848" damping="0" frictionloss="0"/>
      <body name="link2" pos="-0.030399200000000001 -0.0182778 -0.054199999999999998" quat="-0.49999816339744813 0.49999999999662698 0.49999999999662686 0.50000183660255182">
        <inertial pos="-0.089847099999999985 -0.0083822399999999991 0.018408899999999999" quat="-0.062717810536278784 -0.062853154789309779 0.70363192684678266 0.70499508416474099" mass="0.10299999999999999" diaginertia="3.7245056292779723e-05 0.000142486983402127 0.00015087316030509327"/>
        <!-- armature: STS3215-C001's output inertia -->
        <joint name="shoulder_lift" type="hinge" axis="0 0 1" range="-1.74533 1.74533" armature="0.028403363486820848" damping="0" frictionloss="0"/>
        <body name="link3" pos="-0.11257 -0.028000000000000001 1.7376299999999999e-16" quat="0.70710548251123617 -4.3766725580708179e-16 1.8055643788175644e-16 0.70710807985947377">
          <inertial pos="-0.098070099999999993 0.00324376 0.0182831" quat="-0.023708698778033492 0.016095824172612329 0.70744775597025111 -0.706184462176217" mass="0.104" diaginertia="2.8312456912253563e-05 0.00014530364353121695 0.00016026169955652957"/>
          <!-- armature: STS3215-C001's output inertia -->
          <joint name="elbow_flex" type="hinge" axis="0 0 1" range="-1.6899999999999999 1.6899999999999999" armature="0.028403363486820848" damping="0" frictionloss="0"/>
          <body name="link4" pos="-0.13489999999999999 0.0051999999999999998 3.6235500000000001e-17" quat="0.70710548251123617 1.7295535595292473e-15 -1.1162412341786668e-15 -0.70710807985947377">
            <inertial pos="-0.00010331199999999999 -0.038614299999999997 0.028115599999999998" quat="0.17986858999728395 -0.6827265378379388 -0.17966168068075328 0.68502076272123136" mass="0.079000000000000001" diaginertia="1.8943443443779355e-05 2.7447377208972448e-05 3.6826479347248217e-05"/>
            <!-- armature: STS3215-C001's output inertia -->
            <joint name="wrist_flex" type="hinge" axis="0 0 1" range="-1.6580600000000001 1.6580600000000001" armature="0.028403363486820848" damping="0" frictionloss="0"/>
            <body name="link5" pos="5.5511199999999995e-17 -0.061100000000000002 0.018100000000000002" quat="0.017210072492931185 -0.01720813346480466 0.70689865933494744 0.70689601709013705">
              <inertial pos="0.0024453147226697431 0.00015780130358575601 -0.028609724445863533" quat="0.44904757655318406 0.44018199478570885 0.55008882779629287 -0.54954378077809896" mass="0.09900000099999999" diaginertia="3.9852438316081039e-05 4.2657801435821104e-05 6.0639334552485141e-05"/>
              <!-- armature: STS3215-C001's output inertia -->
              <joint name="wrist_roll" type="hinge" axis="0 0 1" range="-2.7438500000000001 2.8412099999999998" armature="0.028403363486820848" damping="0" frictionloss="0"/>
              <site name="tool" pos="-0.0079000000000000008 -0.00021812099999999999 -0.098127400000000004" quat="1.3267948966775328e-06 6.1232258714557587e-17 0.99999999999911982 6.1232258714557587e-17"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <!-- shoulder_pan: STS3215-C001&apos;s stall torque (its catalog entry) -->
    <motor name="shoulder_pan" joint="shoulder_pan" gear="1" forcerange="-1.9122967500000001 1.9122967500000001" ctrlrange="-1.9122967500000001 1.9122967500000001"/>
    <!-- shoulder_lift: STS3215-C001&apos;s stall torque (its catalog entry) -->
    <motor name="shoulder_lift" joint="shoulder_lift" gear="1" forcerange="-1.9122967500000001 1.9122967500000001" ctrlrange="-1.9122967500000001 1.9122967500000001"/>
    <!-- elbow_flex: STS3215-C001&apos;s stall torque (its catalog entry) -->
    <motor name="elbow_flex" joint="elbow_flex" gear="1" forcerange="-1.9122967500000001 1.9122967500000001" ctrlrange="-1.9122967500000001 1.9122967500000001"/>
    <!-- wrist_flex: STS3215-C001&apos;s stall torque (its catalog entry) -->
    <motor name="wrist_flex" joint="wrist_flex" gear="1" forcerange="-1.9122967500000001 1.9122967500000001" ctrlrange="-1.9122967500000001 1.9122967500000001"/>
    <!-- wrist_roll: STS3215-C001&apos;s stall torque (its catalog entry) -->
    <motor name="wrist_roll" joint="wrist_roll" gear="1" forcerange="-1.9122967500000001 1.9122967500000001" ctrlrange="-1.9122967500000001 1.9122967500000001"/>
  </actuator>
</mujoco>
