<mujoco model="a misspelt attribute">
  <worldbody>
    <body name="a">
      <joint name="j1" axis="0 0 1" rnage="-1 1"/>
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>
  </worldbody>
</mujoco>
