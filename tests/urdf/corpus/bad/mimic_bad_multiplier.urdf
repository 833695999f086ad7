<!-- expect: 8: joint 'j' <mimic>: attribute 'multiplier': '2x' is not a number -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <mimic joint="k" multiplier="2x"/>
  </joint>
</robot>
