<?xml version="1.0" encoding="utf-8"?>
<!-- A small room with a plank floor (a trilinear bitmap under rough plastic)
     lit by a ceiling light through a slatted blind (a mask whose opacity
     is a bitmap): textures and masks through every method and the workers.
     The images come from generate.py. -->
<scene version="0.6.0">
	<sensor type="perspective">
		<float name="fov" value="62"/>
		<transform name="toWorld">
			<lookat origin="0, 0.9, 3.4" target="0, 1.0, 0" up="0, 1, 0"/>
		</transform>
		<film type="hdrfilm">
			<integer name="width" value="128"/>
			<integer name="height" value="96"/>
		</film>
	</sensor>

	<!-- Floor: planks repeated four times across, filtered by the default (EWA, here trilinear). -->
	<shape type="rectangle">
		<transform name="toWorld">
			<scale x="2" y="2"/>
			<rotate x="1" angle="-90"/>
		</transform>
		<bsdf type="roughplastic">
			<float name="alpha" value="0.08"/>
			<string name="distribution" value="ggx"/>
			<texture type="bitmap" name="diffuseReflectance">
				<string name="filename" value="planks.png"/>
				<float name="uscale" value="4"/>
				<float name="vscale" value="4"/>
			</texture>
		</bsdf>
	</shape>

	<!-- Back and side walls. -->
	<shape type="rectangle">
		<transform name="toWorld">
			<scale x="2" y="1.5"/>
			<translate y="1.5" z="-2"/>
		</transform>
		<bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.68, 0.62"/></bsdf>
	</shape>
	<shape type="rectangle">
		<transform name="toWorld">
			<scale x="2" y="1.5"/>
			<rotate y="1" angle="90"/>
			<translate x="-2" y="1.5"/>
		</transform>
		<bsdf type="diffuse"><rgb name="reflectance" value="0.45, 0.55, 0.7"/></bsdf>
	</shape>

	<!-- The blind: horizontal slats, opaque where slats.png is white. -->
	<shape type="rectangle">
		<transform name="toWorld">
			<scale x="1.2" y="0.8"/>
			<rotate x="1" angle="90"/>
			<translate y="2.2"/>
		</transform>
		<bsdf type="mask">
			<texture type="bitmap" name="opacity">
				<string name="filename" value="slats.png"/>
				<float name="gamma" value="1"/>
				<string name="filterType" value="nearest"/>
			</texture>
			<bsdf type="twosided">
				<bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.75, 0.6"/></bsdf>
			</bsdf>
		</bsdf>
	</shape>

	<!-- The ceiling light, above the blind, facing down. -->
	<shape type="rectangle">
		<transform name="toWorld">
			<scale x="0.5" y="0.5"/>
			<rotate x="1" angle="90"/>
			<translate y="2.9"/>
		</transform>
		<emitter type="area"><rgb name="radiance" value="12"/></emitter>
	</shape>
</scene>
