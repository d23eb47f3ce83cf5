<!-- White furnace: a unit-albedo diffuse sphere under a uniform sky of
     radiance 1. A correct, energy-conserving renderer shows 1 everywhere. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path"/>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/>
            <integer name="height" value="128"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="sphere">
        <bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf>
    </shape>
</scene>
