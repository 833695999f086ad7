<!-- inertiafromgeom="false": only <inertial> counts; a mesh geom is then fine. -->
<mujoco model="inertia_from_geom_false">
  <compiler inertiafromgeom="false"/>
  <asset>
    <mesh name="tetra" vertex="0 0 0  1 0 0  0 1 0  0 0 1"/>
  </asset>
  <worldbody>
    <body name="a" pos="0 0 1" euler="0 0 20">
      <joint/>
      <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.02 0.02"/>
      <geom type="mesh" mesh="tetra"/>
      <geom type="box" size="0.1 0.2 0.3"/>
    </body>
    <body name="static" pos="1 2 3" euler="10 20 30">
      <geom type="box" size="0.1 0.2 0.3"/>
    </body>
  </worldbody>
</mujoco>
