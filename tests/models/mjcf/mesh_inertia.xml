<!-- Mesh geoms' inertia as MuJoCo computes it, from the files of meshes/ (binary STL, OBJ) and
     from vertices: each <mesh inertia> (legacy, the default; exact; convex, also with
     maxhullvert; shell), scale, refpos, refquat, a mirroring scale, class defaults, mass and
     density, primitives fitted to meshes (the inertia box), mesh geoms in frames and beside
     other geoms, a world mesh geom and a mesh geom whose body has an <inertial>. -->
<mujoco model="mesh_inertia">
  <compiler meshdir="meshes"/>
  <default>
    <default class="mirrored">
      <mesh scale="-1 1 1" inertia="exact"/>
    </default>
  </default>
  <asset>
    <!-- named after its file: "box" -->
    <mesh file="box.stl"/>
    <mesh name="l_exact" file="lshape.stl" inertia="exact" scale="1.2 0.7 2"
          refpos="0.05 0.02 -0.01" refquat="0.9 0.1 0.2 0.3"/>
    <mesh name="l_legacy" file="lshape.obj"/>
    <mesh name="l_convex" file="lshape.stl" inertia="convex"/>
    <mesh name="l_hull5" file="lshape.obj" inertia="convex" maxhullvert="5"/>
    <mesh name="l_mirrored" class="mirrored" file="lshape.obj"/>
    <mesh name="tetra_shell" file="tetra.obj" inertia="shell" scale="2 2 2"/>
    <!-- no faces: the convex hull's (the fifth point is inside) -->
    <mesh name="points" vertex="0 0 0  0.1 0 0  0 0.08 0  0 0 0.06  0.02 0.02 0.02  0.07 0.07 0.05"/>
  </asset>
  <worldbody>
    <geom type="mesh" mesh="box" pos="0 0 -1"/>
    <body name="base" pos="0 0 1">
      <freejoint/>
      <geom type="mesh" mesh="box" pos="0.1 0 0" euler="10 20 30"/>
      <geom type="sphere" size="0.05" pos="0 0.2 0"/>
      <body name="arm" pos="0.2 0 0">
        <joint name="shoulder" type="ball"/>
        <geom type="mesh" mesh="l_exact" quat="0.7 0.7 0 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/>
        <body name="forearm" pos="0.3 0 0">
          <joint name="elbow" axis="0 1 0"/>
          <frame pos="0.05 0 0" euler="0 0 30">
            <geom type="mesh" mesh="l_legacy" mass="0.8"/>
          </frame>
          <body name="hand" pos="0.2 0 0">
            <joint name="wrist" type="slide" axis="1 0 0"/>
            <geom type="mesh" mesh="tetra_shell" density="50"/>
          </body>
        </body>
      </body>
      <body name="convex" pos="-0.2 0 0">
        <joint name="roll" axis="1 0 0"/>
        <geom type="mesh" mesh="l_convex"/>
        <geom type="mesh" mesh="l_hull5" pos="0 0 0.1"/>
      </body>
      <body name="mirrored" pos="0 -0.2 0">
        <joint name="yaw" axis="0 0 1"/>
        <geom type="mesh" mesh="l_mirrored" density="700"/>
        <geom type="mesh" mesh="points" contype="0" conaffinity="0" pos="0 0 0.05"/>
      </body>
      <body name="fitted" pos="0 0.3 0">
        <joint name="pitch" axis="0 1 0"/>
        <geom type="box" mesh="l_convex"/>
        <geom type="capsule" mesh="l_exact" fitscale="1.2" pos="0.1 0 0"/>
        <geom mesh="tetra_shell"/>
        <geom type="cylinder" mesh="points" euler="0 90 0"/>
        <geom type="ellipsoid" mesh="box" shellinertia="true"/>
      </body>
      <body name="explicit" pos="0 0 0.3">
        <joint name="lift" type="slide"/>
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.001 0.002 0.002"/>
        <geom type="mesh" mesh="l_legacy"/>
      </body>
    </body>
  </worldbody>
</mujoco>
