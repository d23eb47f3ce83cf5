<!-- expect: 3: unknown fov_axis 'z' -->
<scene version="3.0.0">
  <sensor type="perspective">
    <string name="fov_axis" value="z"/>
  </sensor>
</scene>
