<!-- expect: 5: boolean value must be true or false -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <boolean name="flip_normals" value="yes"/>
  </shape>
</scene>
