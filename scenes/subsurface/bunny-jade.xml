<!-- bunny-box.xml with its jade bunny (what -D material=jade selects), for
     configs/bench/subsurface.yaml, which names one file per scene. -->
<scene version="3.0.0">
    <default name="material" value="jade"/>
    <include filename="bunny-box.xml"/>
</scene>
