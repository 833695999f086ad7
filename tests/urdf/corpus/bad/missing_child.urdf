<!-- expect: 5: joint 'j': missing <child> -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <parent link="a"/>
  </joint>
</robot>
