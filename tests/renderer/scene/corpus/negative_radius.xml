<!-- expect: 4: radius must be positive -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <float name="radius" value="-1"/>
  </shape>
</scene>
