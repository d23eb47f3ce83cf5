<?xml version="1.0"?>
<!-- The fog box without its fog: the same room, slats and spot in vacuum.
     Written by generate.py; see README.md. -->
<scene version="0.6.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
    <integrator type="volpath"><integer name="maxDepth" value="-1"/></integrator>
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
        <transform name="toWorld"><scale x="0.0825" y="0.0825" z="0.0825"/>
            <rotate y="1" angle="-17"/><translate x="0.185" y="0.0825" z="0.169"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="toWorld"><scale x="0.0825" y="0.165" z="0.0825"/>
            <rotate y="1" angle="17"/><translate x="0.368" y="0.165" z="0.351"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.75"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="toWorld"><scale x="0.07" y="0.003" z="0.006"/>
            <rotate y="1" angle="30"/><translate x="0.3485" y="0.325" z="0.328"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="toWorld"><scale x="0.07" y="0.003" z="0.006"/>
            <rotate y="1" angle="30"/><translate x="0.3485" y="0.325" z="0.35"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="toWorld"><scale x="0.07" y="0.003" z="0.006"/>
            <rotate y="1" angle="30"/><translate x="0.3485" y="0.325" z="0.372"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
    </shape>
    <emitter type="spot">
        <transform name="toWorld"><lookat origin="0.45, 0.5, 0.42" target="0.16, 0, 0.22" up="0, 1, 0"/></transform>
        <float name="cutoffAngle" value="20"/>
        <float name="beamWidth" value="15"/>
        <rgb name="intensity" value="4"/>
    </emitter>
</scene>
