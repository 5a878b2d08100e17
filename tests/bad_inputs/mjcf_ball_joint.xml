<mujoco model="a ball shoulder">
  <worldbody>
    <body name="upper">
      <joint name="shoulder" type="ball"/>
      <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="lower" pos="0 0 0.2">
        <joint name="elbow" axis="0 1 0" range="-1 1" limited="true"/>
        <inertial pos="0 0 0.1" mass="0.5" diaginertia="0.01 0.01 0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
