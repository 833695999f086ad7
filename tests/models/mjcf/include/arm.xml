<mujoco>
  <body name="upper" pos="0 0 0.1" euler="0 0.5 0">
    <joint name="shoulder" axis="0 1 0" range="-1.2 1.2"/>
    <geom class="arm" fromto="0 0 0 0 0 0.3"/>
    <include file="more/forearm.xml"/>
  </body>
</mujoco>
