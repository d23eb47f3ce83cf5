<!-- expect: 5: refers to an object that contains it -->
<scene version="0.6.0">
  <medium type="homogeneous" id="fog">
    <volume name="albedo" type="constvolume"><float name="value" value="0.5"/>
      <shape type="cube"><ref name="interior" id="fog"/></shape></volume>
  </medium>
  <sensor type="perspective"/>
  <emitter type="constant"/>
</scene>
