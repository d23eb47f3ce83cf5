<!-- expect: 4: malformed number '4O' -->
<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="4O"/>
  </sensor>
</scene>
