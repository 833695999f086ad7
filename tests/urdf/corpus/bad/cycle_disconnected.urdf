<!-- expect: 13: joint 'jc': joints form a cycle: 'jc' -> 'ja' -> 'jb' -> 'jc' -->
<robot name="r">
  <link name="root"/>
  <link name="x"/>
  <link name="y"/>
  <link name="z"/>
  <link name="w"/>
  <link name="hanging"/>
  <joint name="j0" type="fixed">
    <parent link="root"/>
    <child link="x"/>
  </joint>
  <joint name="jc" type="fixed">
    <parent link="w"/>
    <child link="y"/>
  </joint>
  <joint name="ja" type="fixed">
    <parent link="y"/>
    <child link="z"/>
  </joint>
  <joint name="jh" type="fixed">
    <parent link="z"/>
    <child link="hanging"/>
  </joint>
  <joint name="jb" type="fixed">
    <parent link="z"/>
    <child link="w"/>
  </joint>
</robot>
