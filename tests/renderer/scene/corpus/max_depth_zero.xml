<!-- expect: 3: max_depth must be -1 (unbounded) or >= 1 -->
<scene version="3.0.0">
  <integrator type="path">
    <integer name="max_depth" value="0"/>
  </integrator>
  <sensor type="perspective"/>
</scene>
