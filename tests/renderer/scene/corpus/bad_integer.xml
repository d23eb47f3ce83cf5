<!-- expect: 5: malformed integer '12.5' -->
<scene version="3.0.0">
  <sensor type="perspective">
    <film type="hdrfilm">
      <integer name="width" value="12.5"/>
    </film>
  </sensor>
</scene>
