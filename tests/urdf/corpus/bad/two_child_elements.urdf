<!-- expect: 8: joint 'j' <child>: second <child> in joint 'j' (the first is on line 7) -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <parent link="a"/>
    <child link="b"/>
    <child link="a"/>
  </joint>
</robot>
