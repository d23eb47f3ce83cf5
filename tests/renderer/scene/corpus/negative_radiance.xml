<!-- expect: 5: radiance must be finite and >= 0 -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <emitter type="area"><rgb name="radiance" value="-1"/></emitter>
  </shape>
</scene>
