<!-- expect: 6: unknown conductor 'Unobtainium' -->
<scene version="3.0.0">
  <sensor type="perspective"/>
  <shape type="sphere">
    <bsdf type="conductor">
      <string name="material" value="Unobtainium"/>
    </bsdf>
  </shape>
</scene>
