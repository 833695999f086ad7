<!-- <include>: files in a subfolder, an include inside an included file (found relative to
     that file), includes inside <worldbody> and <default>. -->
<mujoco model="included">
  <include file="include/options.xml"/>
  <default>
    <include file="include/classes.xml"/>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <joint name="slider" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.1 0.1 0.1"/>
      <include file="include/arm.xml"/>
    </body>
  </worldbody>
</mujoco>
