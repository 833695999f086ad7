<!-- inertiafromgeom="true": the geoms replace an <inertial>, where any geom has mass. -->
<mujoco model="inertia_from_geom_true">
  <compiler inertiafromgeom="true"/>
  <worldbody>
    <body name="replaced" pos="0 0 1">
      <joint/>
      <inertial pos="1 1 1" mass="10" diaginertia="1 1 1"/>
      <geom type="box" size="0.1 0.2 0.3"/>
      <geom type="sphere" size="0.1" pos="0.3 0 0"/>
    </body>
    <body name="kept" pos="0 0 2">
      <joint/>
      <inertial pos="0.1 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>
      <geom type="sphere" size="0.1" mass="0"/>
    </body>
  </worldbody>
</mujoco>
