<!-- expect: 4: file 'no_such_mesh.obj' not found -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="obj">
    <string name="filename" value="no_such_mesh.obj"/>
  </shape>
</scene>
