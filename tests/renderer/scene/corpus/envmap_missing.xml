<!-- expect: 3: file 'sky.exr' not found -->
<scene version="3.0.0">
  <emitter type="envmap"><string name="filename" value="sky.exr"/></emitter>
  <sensor type="perspective"/>
</scene>
