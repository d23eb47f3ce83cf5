<!-- expect: 4: <colour>: unknown element -->
<scene version="3.0.0">
  <bsdf type="diffuse" id="a">
    <colour name="reflectance" value="0.5"/>
  </bsdf>
</scene>
