<!-- expect: 3: <medium>: not supported by bdlc yet -->
<scene version="3.0.0">
  <medium type="homogeneous" id="fog"/>
  <sensor type="perspective"/>
</scene>
