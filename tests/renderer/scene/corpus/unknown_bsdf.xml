<!-- expect: 5: BSDF type 'velvet' is not supported yet -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <bsdf type="velvet"/>
  </shape>
</scene>
