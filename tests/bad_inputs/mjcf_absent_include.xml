<mujoco model="an include that is not there">
  <include file="parts/arm_body.xml"/>
</mujoco>
