<!-- A made-up arm that exercises what MuJoCo's compiler does for armcap: degrees (MJCF's
     default angle unit), default classes and childclass, every orientation form, a body with two
     joints about offset anchors, a joint reference position, a slide joint, a continuous hinge,
     an inertia MuJoCo diagonalizes, one it computes from primitive geoms, a finger off the
     chain, a site as the tip, gravity along a tilted axis, and actuators with gears. -->
<mujoco model="awkward MJCF arm">
  <compiler angle="degree" eulerseq="zyx"/>
  <option gravity="0.5 -0.3 -9.7"/>
  <default>
    <default class="arm">
      <joint damping="0.02" frictionloss="0.01" armature="0.003" limited="true" range="-150 150"/>
      <geom type="capsule" size="0.02" density="1200"/>
    </default>
  </default>
  <worldbody>
    <body name="pedestal" pos="0.1 -0.2 0.05" euler="30 0 0">
      <geom type="box" size="0.05 0.05 0.05"/>
      <body name="turret" pos="0 0 0.08" childclass="arm">
        <inertial pos="0.01 0.002 0.03" mass="0.4" fullinertia="0.0012 0.0011 0.0008 0.00005 -0.00003 0.00002"/>
        <joint name="yaw" axis="0 0 1" limited="false"/>
        <body name="shoulder" pos="0.02 0 0.05" axisangle="1 0 0 90">
          <inertial pos="0.1 0 0.01" quat="0.9 0.1 0.3 -0.2" mass="0.3" diaginertia="0.0004 0.002 0.0021"/>
          <joint name="pitch" axis="0 0 1" pos="0 0 0.01" ref="20"/>
          <joint name="roll" axis="1 0 0" pos="0.03 0 0" range="-90 120"/>
          <body name="forearm" pos="0.2 0 0" xyaxes="0 1 0 -1 0 0">
            <joint name="elbow" axis="0 0 1" pos="0 0.01 0"/>
            <geom fromto="0 0 0 0.15 0 0"/>
            <body name="slider" pos="0.15 0 0" zaxis="1 0 0">
              <inertial pos="0 0 0.02" mass="0.12" diaginertia="0.0001 0.0001 0.00005"/>
              <joint name="extend" type="slide" axis="0 0 1" range="0 0.06" armature="0.05"/>
              <body name="hand" pos="0 0 0.05" quat="0.7 0.1 0.7 0.1">
                <inertial pos="0.01 0 0.02" mass="0.08" diaginertia="0.00004 0.00003 0.00002"/>
                <joint name="wrist" axis="0 1 0" pos="0 0 0.005" ref="-35" range="-100 60"/>
                <site name="pinch" pos="0 0.01 0.07" euler="10 20 30"/>
                <body name="finger" pos="0.02 0 0.04">
                  <inertial pos="0 0 0.01" mass="0.02" diaginertia="2e-6 2e-6 1e-6"/>
                  <joint name="finger" axis="1 0 0" range="0 45"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="yaw" joint="yaw" gear="50" ctrllimited="true" ctrlrange="-0.1 0.08"/>
    <position name="pitch" joint="pitch" kp="20" forcelimited="true" forcerange="-4 5"/>
    <general name="roll" joint="roll" gear="2" forcelimited="true" forcerange="-1.5 1.5"/>
  </actuator>
</mujoco>
