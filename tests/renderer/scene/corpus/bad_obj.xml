<!-- expect: bad_mesh.obj: refers to a vertex that does not exist -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="obj">
    <string name="filename" value="bad_mesh.obj"/>
  </shape>
</scene>
