<!-- expect: 5: malformed XML: Start-end tags mismatch -->
<scene version="3.0.0">
  <bsdf type="diffuse" id="a">
    <rgb name="reflectance" value="0.5">
  </bsdf>
</scene>
