<mujoco>
  <body name="forearm" pos="0 0 0.3">
    <joint name="elbow" axis="0 1 0" ref="0.3"/>
    <geom class="arm" fromto="0 0 0 0.25 0 0"/>
    <site name="hand" pos="0.25 0 0"/>
  </body>
</mujoco>
