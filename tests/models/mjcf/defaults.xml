<!-- Nested default classes, class and childclass on bodies and frames, partial sizes, and
     <freejoint>, which takes nothing from the classes. -->
<mujoco model="defaults">
  <default>
    <joint damping="0.5" armature="0.1" stiffness="2"/>
    <geom type="capsule" size="0.05 0.2" density="500"/>
    <site type="box" size="0.01 0.02 0.03" euler="0 0 45"/>
    <default class="leg">
      <joint type="hinge" axis="0 1 0" range="-30 60" damping="1.5"/>
      <geom size="0.04" rgba="1 0 0 1"/>
      <default class="foot">
        <joint type="slide" axis="0 0 1" range="-0.1 0.1" limited="true" armature="0.3"/>
        <geom type="box" size="0.1 0.05 0.02" mass="2"/>
        <site type="sphere" quat="0 1 0 0"/>
      </default>
    </default>
    <default class="heavy">
      <geom type="sphere" size="0.1" density="8000" euler="0 90 0"/>
    </default>
  </default>
  <worldbody>
    <body name="torso" pos="0 0 1">
      <freejoint name="root"/>
      <geom type="box" size="0.2 0.1 0.05"/>
      <geom class="heavy" pos="0 0 0.1"/>
      <site name="torso_site"/>
      <body name="thigh" childclass="leg" pos="0.2 0 0">
        <joint name="hip"/>
        <geom fromto="0 0 0 0 0 -0.4"/>
        <site name="thigh_site" class="foot" pos="0 0 -0.2"/>
        <body name="shin" pos="0 0 -0.4">
          <joint name="knee" range="-90 0"/>
          <geom pos="0 0 -0.2" euler="0 90 0"/>
          <frame childclass="foot" pos="0 0 -0.4">
            <body name="foot">
              <joint name="ankle_slide"/>
              <joint name="ankle" class="leg" axis="1 0 0"/>
              <geom/>
              <geom class="main" pos="0.1 0 0"/>
              <site/>
            </body>
          </frame>
        </body>
      </body>
    </body>
    <body name="free_default" pos="1 0 1">
      <joint type="free" name="free_joint"/>
      <geom class="heavy"/>
    </body>
  </worldbody>
</mujoco>
