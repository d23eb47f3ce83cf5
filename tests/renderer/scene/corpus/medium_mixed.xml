<!-- expect: 3: give sigmaS and sigmaA, or sigmaT and albedo, not a mix of both -->
<scene version="0.6.0">
  <medium type="homogeneous" id="fog">
    <float name="sigmaS" value="1"/>
    <float name="albedo" value="0.5"/>
  </medium>
  <sensor type="perspective"><ref id="fog"/></sensor>
  <emitter type="constant"/>
</scene>
