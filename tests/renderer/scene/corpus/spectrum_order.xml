<!-- expect: 5: wavelengths must increase -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <bsdf type="diffuse" id="a">
    <spectrum name="reflectance" value="500:0.5, 400:0.2"/>
  </bsdf>
</scene>
