<!-- bunny-box.xml lit only indirectly: its ceiling light turned to face
     the ceiling, 48.8 mm below it (as ../hard-lighting/indirect-light.xml),
     so that everything the camera sees, the bunny included, is lit by
     light the room reflects: where path tracing's next-event estimation
     at the exits finds no light and VPL methods gather it. The milk bunny
     by default, -D material=jade for jade. Written by hand. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
    <default name="material" value="milk"/>
    <integrator type="path"/>
    <sensor type="perspective">
        <float name="fov" value="39.3077"/>
        <string name="fov_axis" value="smaller"/>
        <float name="near_clip" value="10"/>
        <transform name="to_world">
            <lookat origin="278, 273, -800" target="278, 273, -799" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.885809, 0.698859, 0.666422"/></bsdf>
    <bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.570068, 0.0430135, 0.0443706"/></bsdf>
    <bsdf type="diffuse" id="green"><rgb name="reflectance" value="0.105421, 0.37798, 0.076425"/></bsdf>
    <bsdf type="subsurface" id="milk">
        <rgb name="albedo" value="0.95, 0.92, 0.85"/>
        <rgb name="radius" value="6, 4, 2.5"/>
        <float name="eta" value="1.33"/>
    </bsdf>
    <bsdf type="subsurface" id="jade">
        <rgb name="albedo" value="0.35, 0.8, 0.5"/>
        <rgb name="radius" value="8, 16, 10"/>
        <float name="eta" value="1.6"/>
    </bsdf>
    <shape type="obj"><string name="filename" value="../hard-lighting/floor-back.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/ceiling.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/red.obj"/><ref id="red"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/green.obj"/><ref id="green"/></shape>
    <shape type="ply">
        <string name="filename" value="../../../shared/scenes/models/bunny.ply"/>
        <transform name="to_world">
            <translate x="0.017" y="-0.0329874" z="0.0015"/>
            <scale value="1500"/>
            <rotate y="1" angle="200"/>
            <translate x="278" y="0" z="260"/>
        </transform>
        <ref id="$material"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="65" y="52.5"/>
            <rotate x="1" angle="-90"/>
            <translate x="278" y="500" z="279.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="18.387, 10.9873, 2.75357"/></emitter>
    </shape>
</scene>
