<?xml version="1.0"?>
<!-- The cloth slab: a woven tile (1.5 x 1.5 x 1 mm, 48 x 48 x 32) of Gaussian fibers (stddev 0.1, scale 20000/m, albedo 0.95, 0.35, 0.3) tiled and warped over a 1 m slab 1 mm thick.
     Written by generate.py; see README.md. -->
<scene version="0.6.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
    <integrator type="volpath"><integer name="maxDepth" value="-1"/></integrator>
    <medium type="heterogeneous" id="cloth">
        <volume name="density" type="bdlc_tiled">
            <string name="filename" value="cloth-density.vol"/>
            <point name="min" x="-0.5" y="-0.5" z="0.0005"/>
            <point name="max" x="0.5" y="0.5" z="0.0015"/>
            <vector name="tile" x="0.0015" y="0.0015" z="0.001"/>
            <float name="warp" value="0.0003"/>
            <vector name="warp_wavelength" x="0.017" y="0.013" z="1"/>
        </volume>
        <volume name="orientation" type="bdlc_tiled">
            <string name="filename" value="cloth-orientation.vol"/>
            <point name="min" x="-0.5" y="-0.5" z="0.0005"/>
            <point name="max" x="0.5" y="0.5" z="0.0015"/>
            <vector name="tile" x="0.0015" y="0.0015" z="0.001"/>
            <float name="warp" value="0.0003"/>
            <vector name="warp_wavelength" x="0.017" y="0.013" z="1"/>
        </volume>
        <volume name="albedo" type="constvolume"><rgb name="value" value="0.95, 0.35, 0.3"/></volume>
        <float name="scale" value="20000"/>
        <phase type="microflake"><float name="stddev" value="0.1"/></phase>
    </medium>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="toWorld"><lookat origin="0, -0.07, 0.045" target="0, 0, 0.001" up="0, 0, 1"/></transform>
        <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
        <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/></film>
    </sensor>
    <shape type="rectangle">
        <transform name="toWorld"><scale value="0.6"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="toWorld"><scale x="0.5" y="0.5" z="0.0005"/><translate x="0" y="0" z="0.001"/></transform>
        <ref name="interior" id="cloth"/>
    </shape>
    <emitter type="spot">
        <transform name="toWorld"><lookat origin="-0.25, 0.05, 0.045" target="0, 0, 0" up="0, 0, 1"/></transform>
        <float name="cutoffAngle" value="12"/>
        <float name="beamWidth" value="9"/>
        <rgb name="intensity" value="8"/>
    </emitter>
    <shape type="rectangle">
        <transform name="toWorld"><scale value="0.05"/><rotate x="1" angle="180"/><translate x="0.05" y="0.1" z="0.4"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="12"/></emitter>
    </shape>
</scene>
