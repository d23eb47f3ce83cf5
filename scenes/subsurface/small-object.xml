<!-- A subsurface object about the size of its radius (issue 22): spheres of
     radius 40 mm, jade-like (Burley, albedo 0.35/0.8/0.5, d 40/60/50 mm,
     η 1.6) and milky (exponential, albedo 0.9, ℓ 30 mm, η 1), in the
     Cornell room of ../hard-lighting under its ceiling light: most of the
     light that enters leaves elsewhere on the sphere, much of it on the
     far side. Written by hand. -->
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
    <shape type="obj"><string name="filename" value="../hard-lighting/floor-back.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/ceiling.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/red.obj"/><ref id="red"/></shape>
    <shape type="obj"><string name="filename" value="../hard-lighting/green.obj"/><ref id="green"/></shape>
    <shape type="sphere">
        <point name="center" x="190" y="40" z="250"/>
        <float name="radius" value="40"/>
        <bsdf type="subsurface">
            <rgb name="albedo" value="0.35, 0.8, 0.5"/>
            <rgb name="radius" value="40, 60, 50"/>
            <float name="eta" value="1.6"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="360" y="40" z="200"/>
        <float name="radius" value="40"/>
        <bsdf type="subsurface">
            <string name="profile" value="exponential"/>
            <rgb name="albedo" value="0.9"/>
            <rgb name="radius" value="30"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../hard-lighting/light.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.936461, 0.740433, 0.705267"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="18.387, 10.9873, 2.75357"/></emitter>
    </shape>
</scene>
