<!-- expect: 5: g = 1.5 must lie in (-1, 1) -->
<scene version="3.0.0">
  <medium type="homogeneous" id="fog">
    <phase type="hg">
      <float name="g" value="1.5"/>
    </phase>
  </medium>
  <sensor type="perspective"><ref id="fog"/></sensor>
  <emitter type="constant"/>
</scene>
