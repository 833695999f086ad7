<!-- <frame>: nested, around bodies, joints, geoms, sites and an <inertial>, with childclass. -->
<mujoco model="frames">
  <default>
    <default class="slow">
      <joint damping="4"/>
    </default>
  </default>
  <worldbody>
    <frame name="f0" pos="0 0 1" euler="0 0 90">
      <site name="world_frame_site" pos="1 0 0" euler="0 90 0"/>
      <body name="a" pos="1 0 0" euler="90 0 0">
        <joint axis="1 0 0" pos="0 0 0.1"/>
        <frame pos="0.1 0.2 0.3" axisangle="1 1 1 120">
          <joint type="slide" axis="1 0 0" pos="0.1 0 0"/>
          <geom type="box" size="0.1 0.2 0.3" pos="0.1 0 0"/>
          <site name="in_frame" pos="0 0.1 0" zaxis="1 0 0"/>
          <frame childclass="slow" xyaxes="0 1 0 -1 0 0" pos="0 0 0.2">
            <joint type="hinge" axis="0 0 1"/>
            <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.02"/>
            <body name="b" pos="0.2 0 0" quat="0 1 0 0">
              <joint/>
              <frame pos="0.3 0 0" euler="0 45 0">
                <inertial pos="0 0.1 0" mass="1.5" diaginertia="0.01 0.02 0.025" euler="0 0 30"/>
              </frame>
              <geom type="sphere" size="0.05"/>
            </body>
          </frame>
        </frame>
      </body>
    </frame>
    <body name="c" pos="0 -1 0">
      <joint type="ball" pos="0.1 0.1 0.1"/>
      <geom type="box" size="0.1 0.1 0.1"/>
    </body>
  </worldbody>
</mujoco>
