<!-- Masses and inertias: <inertial> with diaginertia, fullinertia and orientations; geoms
     with fromto, mass, density, shellinertia, a group outside inertiagrouprange; static,
     mocap and empty bodies; several top-level bodies. -->
<mujoco model="inertia">
  <compiler inertiagrouprange="0 2"/>
  <asset>
    <hfield name="terrain" nrow="2" ncol="2" size="1 2 0.5 0.1"/>
  </asset>
  <worldbody>
    <geom type="plane" size="5 5 0.1"/>
    <site name="origin"/>
    <body name="diag" pos="1 0 0">
      <joint type="slide" axis="0 0 1"/>
      <inertial pos="0.1 0.2 0.3" mass="2" diaginertia="0.1 0.2 0.25" euler="10 20 30"/>
      <geom size="0.5"/>
    </body>
    <body name="full" pos="2 0 0">
      <joint/>
      <inertial pos="0 0.1 0" mass="3" fullinertia="0.3 0.4 0.5 0.01 -0.02 0.03"/>
    </body>
    <body name="inertial_quat" pos="3 0 0">
      <joint/>
      <inertial pos="0 0 0" mass="1" diaginertia="1 2 2.5" quat="0.5 0.5 -0.5 0.5"/>
    </body>
    <body name="solids" pos="0 1 0">
      <joint type="ball"/>
      <geom type="sphere" size="0.1" pos="0.2 0 0"/>
      <geom type="capsule" fromto="0 0 0 0.3 0.2 0.1" size="0.05"/>
      <geom type="cylinder" fromto="0 0 0 -0.2 0.1 0.3" size="0.04" density="2000"/>
      <geom type="box" fromto="0 0 0 0 -0.3 0" size="0.06" mass="0.7"/>
      <geom type="ellipsoid" fromto="0.1 0.1 0.1 0.1 0.1 0.4" size="0.05"/>
      <geom type="box" size="0.1 0.2 0.3" group="3"/>
      <geom type="box" size="0.1 0.2 0.3" mass="0"/>
      <geom type="sphere" size="0.2" density="0" pos="1 1 1"/>
    </body>
    <body name="shells" pos="0 2 0">
      <joint type="slide" axis="1 0 0"/>
      <geom type="sphere" size="0.1" shellinertia="true" pos="0 0 0.3"/>
      <geom type="capsule" size="0.05 0.1" shellinertia="true" euler="0 90 0"/>
      <geom type="cylinder" size="0.05 0.1" shellinertia="true" pos="0.2 0 0"/>
      <geom type="ellipsoid" size="0.05 0.08 0.1" shellinertia="true" pos="0 0.2 0"/>
      <geom type="box" size="0.05 0.08 0.1" shellinertia="true" mass="0.3" pos="0 -0.2 0"/>
    </body>
    <body name="one_shell" pos="0 3 0">
      <joint/>
      <geom type="ellipsoid" size="0.05 0.08 0.1" shellinertia="true" euler="10 0 0"/>
    </body>
    <body name="static" pos="0 0 2" euler="0 0 30">
      <geom type="box" size="0.1 0.1 0.1"/>
      <geom type="hfield" hfield="terrain" pos="0 0 1"/>
      <body name="empty_static" pos="0.5 0.5 0.5" euler="0 30 0"/>
    </body>
    <body name="mocap" mocap="true" pos="1 1 1" quat="0 0 0 1">
      <geom type="sphere" size="0.1"/>
      <geom type="plane" size="1 1 0.1"/>
    </body>
    <frame pos="0 0 3" euler="0 0 90">
      <body name="empty_in_frame" pos="1 0 0"/>
    </frame>
    <body name="moving_parent" pos="4 0 0">
      <joint/>
      <body name="welded_child" pos="0 0 1">
        <geom type="sphere" size="0.2"/>
      </body>
    </body>
    <body name="geoms_replace_inertial" pos="5 0 0">
      <joint/>
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <geom type="box" size="0.1 0.2 0.3" group="5"/>
    </body>
  </worldbody>
</mujoco>
