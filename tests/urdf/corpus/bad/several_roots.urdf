<!-- expect: 4: link 'b': is a second root; 3 links are no joint's child ('a', 'b', 'd'), a URDF tree has exactly one -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="j" type="fixed">
    <parent link="b"/>
    <child link="c"/>
  </joint>
</robot>
