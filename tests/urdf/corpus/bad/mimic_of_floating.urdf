<!-- expect: 13: joint 'j' <mimic>: a continuous joint cannot mimic a floating joint (floating and planar joints cannot mimic or be mimicked) -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="f" type="floating">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="j" type="continuous">
    <parent link="b"/>
    <child link="c"/>
    <mimic joint="f"/>
  </joint>
</robot>
