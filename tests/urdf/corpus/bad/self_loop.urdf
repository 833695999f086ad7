<!-- expect: 5: joint 'j': parent and child are the same link 'b' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <parent link="b"/>
    <child link="b"/>
  </joint>
</robot>
