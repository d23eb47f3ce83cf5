<!-- expect: 6: parameter 'roughness' -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <bsdf type="diffuse">
      <float name="roughness" value="0.1"/>
    </bsdf>
  </shape>
</scene>
