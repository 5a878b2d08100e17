<mujoco model="an overlay comment edited by hand">
  <!-- armcap overlay: the actuators, supply and tip of the robot it was written from.
    {
      "schema": "armcap.robot/1",
      "tip": "tool",
      "actuators": {"j": "STS3215-C001",}
    }
  -->
  <worldbody>
    <body name="a">
      <joint name="j" axis="0 0 1" range="-1 1"/>
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <site name="tool" pos="0.2 0 0"/>
    </body>
  </worldbody>
</mujoco>
