<!-- expect: 4: scales the sphere non-uniformly -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <transform name="to_world"><scale x="1" y="2" z="1"/></transform>
  </shape>
</scene>
