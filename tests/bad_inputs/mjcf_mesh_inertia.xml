<mujoco model="inertia from a mesh">
  <asset>
    <mesh name="shell" file="shell.stl"/>
  </asset>
  <worldbody>
    <body name="link">
      <joint name="j" axis="0 0 1" range="-1 1" limited="true"/>
      <geom type="mesh" mesh="shell"/>
    </body>
  </worldbody>
</mujoco>
