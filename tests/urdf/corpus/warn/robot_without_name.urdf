<!-- expect: 2: <robot>: missing attribute 'name'; the robot is called 'robot' -->
<robot>
  <link name="a"/>
</robot>
