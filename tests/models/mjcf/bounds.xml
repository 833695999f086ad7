<!-- boundmass, boundinertia, balanceinertia, settotalmass (which scales every body). -->
<mujoco model="bounds">
  <compiler boundmass="0.25" boundinertia="0.002" balanceinertia="true" settotalmass="7.5"/>
  <worldbody>
    <body name="light" pos="0 0 1">
      <joint/>
      <geom type="sphere" size="0.01"/>
    </body>
    <body name="unbalanced" pos="1 0 0">
      <joint type="slide"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.5"/>
    </body>
    <body name="massless" pos="2 0 0">
      <joint type="ball"/>
    </body>
    <body name="static" pos="3 0 0">
      <geom type="box" size="0.2 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
