<!-- Every orientation form on bodies, frames, geoms and sites (angles in degrees, the default
     eulerseq xyz: about the rotating axes); joints with anchors, several in one body. -->
<mujoco model="orientations">
  <option gravity="0.5 -0.25 -9.5"/>
  <worldbody>
    <site name="world_quat" pos="0.1 0.2 0.3" quat="2 0.1 -0.3 0.5"/>
    <site name="world_euler" euler="10 -20 30"/>
    <body name="quat" pos="0.1 0.2 0.3" quat="0.9 0.1 -0.2 0.3">
      <joint name="ball" type="ball" pos="0.05 -0.02 0.1" damping="0.3" armature="0.01"/>
      <geom type="capsule" size="0.05 0.2" quat="1 1 0 0"/>
      <site name="s_axisangle" pos="0 0 0.1" axisangle="1 2 3 45"/>
      <body name="axisangle" pos="0 0 -0.4" axisangle="0 1 1 -60">
        <joint name="hinge_x" type="hinge" axis="2 0 0" pos="0.1 0 0" ref="10" springref="20"
               stiffness="3" damping="0.5" range="-45 90"/>
        <joint name="slide_y" type="slide" axis="0 1 1" pos="0 0.2 0" ref="0.1" springref="-0.2"
               range="-0.5 0.5" armature="0.2"/>
        <joint name="hinge_z" axis="0 0 1" pos="-0.1 0 0.3" limited="false" range="-10 10"/>
        <geom type="box" size="0.1 0.05 0.02" xyaxes="0 1 0 -1 0 0.2" pos="0.1 0 0"/>
        <geom type="sphere" size="0.07" pos="-0.1 0.05 0"/>
        <site name="s_xyaxes" xyaxes="1 1 0 -1 1 1"/>
        <body name="xyaxes" pos="0.3 0 0" xyaxes="0 0 1 0 1 0">
          <joint name="hinge_y" axis="0 1 0" range="0 120"/>
          <geom type="cylinder" size="0.03 0.1" zaxis="1 1 0"/>
          <site name="s_zaxis" zaxis="0 0 -1"/>
          <site name="s_zaxis2" zaxis="0.3 -0.4 0.5" pos="0.01 0.02 0.03"/>
          <body name="zaxis" pos="0 0.2 0" zaxis="1 0 1">
            <joint name="ball2" type="ball" pos="0 0 0.05" range="0 70"/>
            <geom type="ellipsoid" size="0.05 0.08 0.1" euler="30 40 50"/>
            <body name="euler" pos="0 0 0.2" euler="15 -25 35">
              <joint type="slide" axis="1 0 0"/>
              <joint type="slide" axis="0 1 0" pos="0.3 0 0"/>
              <joint type="hinge" axis="0 0 1" pos="0 0.3 0"/>
              <geom type="box" size="0.02 0.03 0.04" axisangle="1 0 0 30"/>
              <site name="s_euler" euler="90 0 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
