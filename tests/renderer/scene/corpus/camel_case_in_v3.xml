<!-- expect: 4: parameter 'fovAxis' -->
<scene version="3.0.0">
  <sensor type="perspective">
    <string name="fovAxis" value="x"/>
  </sensor>
</scene>
