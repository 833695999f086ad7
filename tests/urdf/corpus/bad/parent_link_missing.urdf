<!-- expect: 5: joint 'j': parent link 'base' does not exist -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <parent link="base"/>
    <child link="b"/>
  </joint>
</robot>
