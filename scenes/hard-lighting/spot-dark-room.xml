<!-- One narrow spot light (10° cone) from the ceiling; the rest of the room is lit only by what the small patch reflects.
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
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="420, 540, 150" target="420, 0, 150" up="0, 0, 1"/>
        </transform>
        <float name="cutoff_angle" value="5"/>
        <float name="beam_width" value="3.75"/>
        <rgb name="intensity" value="1000000"/>
    </emitter>
</scene>
