<!-- Where bunny-box.xml's bunny is seen: the bunny alone, emitting 1, under
     the same camera (nothing in the box stands in front of it). Rendered
     with `bdlc render bunny-mask.xml --method pt --spp 16`, it is the mask
     of `bdlc compare --mask` (pixels of luminance ≥ 0.5). -->
<scene version="3.0.0">
    <default name="res" value="128"/>
    <sensor type="perspective">
        <float name="fov" value="39.3077"/>
        <string name="fov_axis" value="smaller"/>
        <float name="near_clip" value="10"/>
        <transform name="to_world">
            <lookat origin="278, 273, -800" target="278, 273, -799" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="ply">
        <string name="filename" value="../../../shared/scenes/models/bunny.ply"/>
        <transform name="to_world">
            <translate x="0.017" y="-0.0329874" z="0.0015"/>
            <scale value="1500"/>
            <rotate y="1" angle="200"/>
            <translate x="278" y="0" z="260"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="1"/></emitter>
    </shape>
</scene>
