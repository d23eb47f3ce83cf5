<?xml version="1.0"?>
<!-- The smoke plume (32 x 64 x 32 grid, scale 40/m, albedo 0.9) in the box under its light.
     Written by generate.py; see README.md. -->
<scene version="0.6.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
    <integrator type="volpath"><integer name="maxDepth" value="-1"/></integrator>
    <medium type="heterogeneous" id="smoke">
        <volume name="density" type="gridvolume"><string name="filename" value="smoke.vol"/></volume>
        <volume name="albedo" type="constvolume"><float name="value" value="0.9"/></volume>
        <float name="scale" value="40"/>
    </medium>
    <sensor type="perspective">
        <float name="fov" value="39.3077"/>
        <string name="fovAxis" value="smaller"/>
        <transform name="toWorld"><lookat origin="0.2775, 0.273, -0.8" target="0.2775, 0.273, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
        <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/></film>
    </sensor>
    <shape type="rectangle">
        <transform name="toWorld"><matrix value="0.2775 0 -0 0.2775 0 0 1 0 0 -0.2775 0 0.2775 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><matrix value="0.2775 0 0 0.2775 0 0 -1 0.555 0 0.2775 0 0.2775 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><matrix value="0 0.2775 0 0.2775 0.2775 0 0 0.2775 0 0 -1 0.555 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><matrix value="0 0 1 0 0.2775 0 0 0.2775 0 0.2775 0 0.2775 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.14, 0.45, 0.091"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><matrix value="0 0 -1 0.555 0 0.2775 0 0.2775 0.2775 0 0 0.2775 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.63, 0.065, 0.05"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="toWorld"><scale x="0.1" y="0.2" z="0.1"/><translate x="0.29" y="0.2" z="0.3"/></transform>
        <ref name="interior" id="smoke"/>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><matrix value="0.065 0 0 0.2775 0 0 -1 0.554 0 0.0525 0 0.2775 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="30"/></emitter>
    </shape>
</scene>
