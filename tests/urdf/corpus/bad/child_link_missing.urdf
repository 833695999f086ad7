<!-- expect: 5: joint 'j': child link 'c' does not exist -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <parent link="a"/>
    <child link="c"/>
  </joint>
</robot>
