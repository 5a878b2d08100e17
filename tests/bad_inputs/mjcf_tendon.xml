<mujoco model="a tendon across two joints">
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
  <tendon>
    <fixed name="cable" limited="true" range="-0.5 0.5">
      <joint joint="j1" coef="1"/>
      <joint joint="j2" coef="1"/>
    </fixed>
  </tendon>
</mujoco>
