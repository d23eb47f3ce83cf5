<!-- expect: 3: needs a 'density' volume -->
<scene version="0.6.0">
  <medium type="heterogeneous" id="smoke">
    <volume name="albedo" type="constvolume"><float name="value" value="0.5"/></volume>
  </medium>
  <shape type="cube"><ref name="interior" id="smoke"/></shape>
  <sensor type="perspective"/>
  <emitter type="constant"/>
</scene>
