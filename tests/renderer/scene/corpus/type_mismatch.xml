<!-- expect: 4: parameter 'fov': expected float, found string -->
<scene version="3.0.0">
  <sensor type="perspective">
    <string name="fov" value="wide"/>
  </sensor>
</scene>
