<!-- 225 dim point lights on a 15×15 grid 19 units below the ceiling, as much light in all as one point light near a wall.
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
    <emitter type="point"><point name="position" x="100" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="100" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="125.429" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="150.857" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="176.286" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="201.714" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="227.143" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="252.571" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="278" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="303.429" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="328.857" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="354.286" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="379.714" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="405.143" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="430.571" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="100"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="125.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="151.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="177.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="202.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="228.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="254.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="280"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="305.714"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="331.429"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="357.143"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="382.857"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="408.571"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="434.286"/><rgb name="intensity" value="178"/></emitter>
    <emitter type="point"><point name="position" x="456" y="529.8" z="460"/><rgb name="intensity" value="178"/></emitter>
</scene>
