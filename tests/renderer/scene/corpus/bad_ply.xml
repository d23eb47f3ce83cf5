<!-- expect: truncated.ply: PLY data ends early -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="ply">
    <string name="filename" value="truncated.ply"/>
  </shape>
</scene>
