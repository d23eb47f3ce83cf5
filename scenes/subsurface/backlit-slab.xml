<!-- Translucency (issue 22): a panel 1.2 × 0.9 m and 2 cm thick of a milky
     subsurface material (Burley, albedo 0.95/0.9/0.8, radius 1.5/1/0.6 cm,
     η 1.4) standing on a diffuse floor, a small bright light 0.5 m behind
     it: the camera sees the light's glow through the panel, and the floor
     lit around it. Written by hand. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
    <integrator type="path"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0.6, 0, 2.5" target="0, -0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="3"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale x="0.6" y="0.45" z="0.01"/><translate y="-0.55"/></transform>
        <bsdf type="subsurface">
            <rgb name="albedo" value="0.95, 0.9, 0.8"/>
            <rgb name="radius" value="0.015, 0.01, 0.006"/>
            <float name="eta" value="1.4"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.5" z="-0.5"/>
        <float name="radius" value="0.05"/>
        <emitter type="area"><rgb name="radiance" value="300, 270, 225"/></emitter>
    </shape>
</scene>
