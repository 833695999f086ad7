<mujoco>
  <compiler angle="radian"/>
  <option gravity="0 0 -3.7"/>
</mujoco>
