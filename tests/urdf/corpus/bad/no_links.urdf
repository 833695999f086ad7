<!-- expect: 2: <robot>: robot 'empty' has no <link> -->
<robot name="empty">
  <material name="blue"/>
</robot>
