<!-- Angles in radians; euler about the fixed axes (uppercase eulerseq). -->
<mujoco model="extrinsic_radian">
  <compiler angle="radian" eulerseq="ZYX"/>
  <worldbody>
    <site euler="0.1 0.2 0.3"/>
    <body name="a" euler="0.3 -0.5 1.2" pos="0 0 1">
      <joint name="h" axis="1 0 0" range="-1 1.5" ref="0.2" springref="-0.3"/>
      <joint name="b" type="ball" range="0 0.8" pos="0 0 0.1"/>
      <geom type="capsule" fromto="0 0 0 0.3 0.1 -0.2" size="0.04"/>
      <site name="axisangle" axisangle="0 0 1 1.5707963267948966"/>
      <body name="b" euler="1 2 3" pos="0.3 0.1 -0.2">
        <joint axis="0 1 0" range="-0.5 0.5"/>
        <geom type="box" size="0.05 0.06 0.07" euler="0.5 0.6 0.7"/>
      </body>
    </body>
  </worldbody>
</mujoco>
