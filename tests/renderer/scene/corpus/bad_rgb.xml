<!-- expect: 5: expected 1 or 3 values -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <bsdf type="diffuse" id="a">
    <rgb name="reflectance" value="0.5, 0.2"/>
  </bsdf>
</scene>
