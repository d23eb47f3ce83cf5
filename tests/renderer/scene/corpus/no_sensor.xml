<!-- expect: 1: the scene has no <sensor> -->
<scene version="3.0.0">
  <shape type="sphere"/>
</scene>
