<!-- The closed-sphere oracle: inside a diffuse sphere of radius 1 and albedo
     1/2, a point light of intensity π at the centre; direct light is 1/2
     everywhere, and with all interreflections the radiance is exactly 1. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path"/>
    <sensor type="perspective">
        <float name="fov" value="90"/>
        <float name="near_clip" value="0.001"/>
        <transform name="to_world">
            <lookat origin="0.2, 0.1, 0.3" target="0, 0, -1" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/>
            <integer name="height" value="128"/>
        </film>
    </sensor>
    <emitter type="point">
        <point name="position" x="0" y="0" z="0"/>
        <rgb name="intensity" value="3.14159265"/>
    </emitter>
    <shape type="sphere">
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
</scene>
