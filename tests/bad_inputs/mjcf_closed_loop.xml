<mujoco model="a closed loop">
  <worldbody>
    <body name="a">
      <joint name="j1" axis="0 0 1" range="-1 1" limited="true"/>
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="b" pos="0.2 0 0">
        <joint name="j2" axis="0 0 1" range="-1 1" limited="true"/>
        <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="pinned" body1="b" body2="world" anchor="0.2 0 0"/>
  </equality>
</mujoco>
