<!-- expect: 5: matrix needs 16 (4x4) or 9 (3x3) values, found 5 -->
<scene version="3.0.0">
  <sensor type="perspective">
    <transform name="to_world">
      <matrix value="1 0 0 0 1"/>
    </transform>
  </sensor>
</scene>
