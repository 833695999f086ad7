<mujoco>
  <joint damping="0.7"/>
  <default class="arm">
    <geom type="capsule" size="0.03"/>
  </default>
</mujoco>
