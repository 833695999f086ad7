<!-- expect: 8: joint 'j' <dynamics>: attribute 'damping': '0.1f' is not a number -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <dynamics damping="0.1f"/>
  </joint>
</robot>
