<mujoco model="an include of itself">
  <include file="mjcf_include_itself.xml"/>
</mujoco>
