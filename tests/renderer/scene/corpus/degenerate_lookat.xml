<!-- expect: 5: origin and target coincide -->
<scene version="3.0.0">
  <sensor type="perspective">
    <transform name="to_world">
      <lookat origin="1,2,3" target="1,2,3" up="0,1,0"/>
    </transform>
  </sensor>
</scene>
