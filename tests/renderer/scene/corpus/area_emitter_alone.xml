<!-- expect: 4: an area emitter must be nested in (or referenced by) a shape -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <emitter type="area"/>
</scene>
