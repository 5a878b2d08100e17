<mujoco model="assets">
  <compiler angle="radian" meshdir="meshes" texturedir="textures"/>
  <size njmax="500" nconmax="100" nstack="1000000"/>
  <asset>
    <mesh file="base.stl"/>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"/>
    <texture type="skybox" file="sky.png"/>
    <hfield name="floor" file="floor.png" size="1 1 0.1 0.1"/>
    <material name="m" texture="grid"/>
  </asset>
  <include file="missing_part.xml"/>
  <worldbody>
    <geom type="hfield" hfield="floor"/>
    <body name="a">
      <joint name="j" axis="0 0 1" range="-1 1"/>
      <geom type="mesh" mesh="base" material="m"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>
    </body>
  </worldbody>
</mujoco>
