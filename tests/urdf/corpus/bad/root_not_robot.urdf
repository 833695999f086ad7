<!-- expect: 2: root element is <model>, expected <robot> -->
<model name="r">
  <link name="a"/>
</model>
