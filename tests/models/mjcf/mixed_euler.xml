<!-- A mixed euler sequence: rotating z, then fixed Y, then rotating x. -->
<mujoco model="mixed_euler">
  <compiler eulerseq="zYx"/>
  <worldbody>
    <body name="a" euler="10 20 30">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.2 0.3" euler="-40 50 -60"/>
      <site euler="70 -80 90"/>
      <body name="b" euler="-15 35 145" pos="0.2 0 0">
        <joint axis="1 1 0"/>
        <geom size="0.05"/>
      </body>
    </body>
  </worldbody>
</mujoco>
