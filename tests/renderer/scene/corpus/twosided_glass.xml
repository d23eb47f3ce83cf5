<!-- expect: 5: cannot wrap a transmissive one -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <bsdf type="twosided">
      <bsdf type="dielectric"/>
    </bsdf>
  </shape>
</scene>
