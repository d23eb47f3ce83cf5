<!-- The sharp-glossy box of configs/bench/boxes.yaml: the Cornell room of
     ../hard-lighting (its usual ceiling light) with a sharply glossy floor
     and back wall (rough plastic, GGX α 0.02, over the usual white) and two
     blocks of rough gold (GGX α 0.05). What VPL rendering clamps away: the
     light and the blocks mirrored in the floor, and the light the blocks
     throw back onto it. Written by hand; the meshes are ../hard-lighting's. -->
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
    <bsdf type="roughplastic" id="glossy-white">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.02"/>
        <rgb name="diffuse_reflectance" value="0.6, 0.47, 0.45"/>
    </bsdf>
    <bsdf type="roughconductor" id="gold">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.05"/>
        <string name="material" value="Au"/>
    </bsdf>
    <shape type="obj"><string name="filename" value="../hard-lighting/floor-back.obj"/><ref id="glossy-white"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/ceiling.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/blocks.obj"/><ref id="gold"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/red.obj"/><ref id="red"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/green.obj"/><ref id="green"/></shape>
    <shape type="obj">
        <string name="filename" value="../hard-lighting/light.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.936461, 0.740433, 0.705267"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="18.387, 10.9873, 2.75357"/></emitter>
    </shape>
</scene>
