<!-- The usual light turned to face the ceiling, 48.8 units below it: every surface the camera sees is lit only indirectly (the camera sees the panel's black back).
     Written by generate.py; see README.md. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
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
    <shape type="obj"><string name="filename" value="floor-back.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="ceiling.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="blocks.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="red.obj"/><ref id="red"/></shape>
    <shape type="obj"><string name="filename" value="green.obj"/><ref id="green"/></shape>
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
