<!-- The subsurface bunny box (issue 22): the Cornell room of ../hard-lighting
     (millimetres, its usual ceiling light) with the Stanford bunny
     (../../../shared/scenes/models/bunny.ply, 69 451 triangles, Stanford's
     terms: acknowledge the Stanford Computer Graphics Laboratory) about
     230 mm wide in a subsurface material: `milk` (the default: Burley,
     albedo 0.95/0.92/0.85, radius 6/4/2.5 mm, η 1.33) or `jade` (Burley,
     albedo 0.35/0.8/0.5, radius 8/16/10 mm, η 1.6), chosen by
     -D material=jade. The paper's café dragon stand-in. The scanned bunny
     has five small holes in its base: light that would leave through them
     is lost (see README). Written by hand. -->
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
    <shape type="obj">
        <string name="filename" value="../hard-lighting/light.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.936461, 0.740433, 0.705267"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="18.387, 10.9873, 2.75357"/></emitter>
    </shape>
</scene>
