<!-- expect: 5: reference to undefined id 'gold' -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <ref id="gold"/>
  </shape>
</scene>
