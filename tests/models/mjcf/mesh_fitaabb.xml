<!-- Primitives fitted to meshes by their bounding box (compiler fitaabb), the files found
     through assetdir with strippath (the directory in `file` dropped), inertia from a mesh
     geom whose class sets its density. -->
<mujoco model="mesh_fitaabb">
  <compiler assetdir="meshes" strippath="true" fitaabb="true"/>
  <default>
    <default class="light">
      <geom density="300"/>
    </default>
  </default>
  <asset>
    <mesh name="l" file="anywhere/lshape.stl"/>
    <mesh name="tetra" file="tetra.obj" inertia="exact"/>
  </asset>
  <worldbody>
    <body name="sphere">
      <joint axis="1 0 0"/>
      <geom type="sphere" mesh="l"/>
    </body>
    <body name="capsule" pos="0.5 0 0">
      <joint axis="0 1 0"/>
      <geom type="capsule" mesh="l" fitscale="0.9"/>
      <geom class="light" type="mesh" mesh="tetra" pos="0 0 0.2"/>
    </body>
    <body name="cylinder" pos="1 0 0">
      <joint type="ball"/>
      <geom type="cylinder" mesh="tetra"/>
    </body>
    <body name="box" pos="1.5 0 0">
      <joint type="slide" axis="0 0 1"/>
      <geom type="box" mesh="tetra" euler="0 0 45"/>
      <geom type="ellipsoid" mesh="l"/>
    </body>
  </worldbody>
</mujoco>
