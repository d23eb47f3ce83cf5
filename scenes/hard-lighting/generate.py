#!/usr/bin/env python3
"""Writes the hard-lighting scene set: one Cornell-box room, seven kinds of
light that standard VPL rendering finds hard. Run from anywhere; it rewrites
the .obj and .xml files beside it (they are committed, so nobody needs it to
render). Geometry: the Cornell box as measured by the Cornell Program of
Computer Graphics (the data of Mitsuba's cbox), as in bdlc's built-in scene."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# Quads as four corners in the order that makes the face point into the room
# (counter-clockwise seen from the front: diffuse surfaces are one-sided).
FLOOR = [(552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2)]
CEILING = [(556, 548.8, 0), (556, 548.8, 559.2), (0, 548.8, 559.2), (0, 548.8, 0)]
BACK = [(549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2), (556, 548.8, 559.2)]
GREEN = [(0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2)]
RED = [(552.8, 0, 0), (549.6, 0, 559.2), (556, 548.8, 559.2), (556, 548.8, 0)]
FRONT = [(0, 0, 0), (556, 0, 0), (556, 548.8, 0), (0, 548.8, 0)]
SHORT_TOP = [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)]
TALL_TOP = [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)]


def block(top):
    quads = [top]
    for i in range(4):
        a, b = top[i], top[(i + 1) % 4]
        quads.append([(a[0], 0, a[2]), (b[0], 0, b[2]), b, a])
    return quads


def green_wall_with_window(y0, y1, z0, z1):
    """The green wall (x = 0) with a rectangular hole y0..y1 × z0..z1."""
    def quad(ya, yb, za, zb):
        return [(0, ya, zb), (0, ya, za), (0, yb, za), (0, yb, zb)]
    return [quad(0, y0, 0, 559.2), quad(y1, 548.8, 0, 559.2),
            quad(y0, y1, 0, z0), quad(y0, y1, z1, 559.2)]


def write_obj(name, quads):
    lines = [f"# {name}: written by generate.py"]
    for q in quads:
        for v in q:
            lines.append("v {:g} {:g} {:g}".format(*v))
    for i in range(len(quads)):
        b = 4 * i + 1
        lines.append(f"f {b} {b + 1} {b + 2} {b + 3}")
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")


WHITE = "0.885809, 0.698859, 0.666422"
CBOX_CAMERA = """    <sensor type="perspective">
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
    </sensor>"""
INSIDE_CAMERA = CBOX_CAMERA.replace('origin="278, 273, -800" target="278, 273, -799"',
                                    'origin="278, 273, 20" target="330, 200, 559.2"').replace(
                                        '"39.3077"', '"75"')


def room(shapes, ceiling=True, front=False, green_window=None):
    out = [f"""    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="{WHITE}"/></bsdf>
    <bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.570068, 0.0430135, 0.0443706"/></bsdf>
    <bsdf type="diffuse" id="green"><rgb name="reflectance" value="0.105421, 0.37798, 0.076425"/></bsdf>"""]
    def obj(f, bsdf):
        out.append(f'    <shape type="obj"><string name="filename" value="{f}"/>'
                   f'<ref id="{bsdf}"/></shape>')
    obj("floor-back.obj", "white")
    if ceiling:
        obj("ceiling.obj", "white")
    if front:
        obj("front.obj", "white")
    obj("blocks.obj", "white")
    obj("red.obj", "red")
    obj("green-window.obj" if green_window else "green.obj", "green")
    return "\n".join(out + shapes)


def scene(name, comment, body, camera=CBOX_CAMERA, res=128, spp=64):
    text = f"""<!-- {comment}
     Written by generate.py; see README.md. -->
<scene version="3.0.0">
    <default name="spp" value="{spp}"/>
    <default name="res" value="{res}"/>
    <integrator type="path"/>
{camera}
{body}
</scene>
"""
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)


def point(p, intensity):
    return (f'    <emitter type="point"><point name="position" x="{p[0]:g}" y="{p[1]:g}" '
            f'z="{p[2]:g}"/><rgb name="intensity" value="{intensity}"/></emitter>')


def main():
    write_obj("floor-back.obj", [FLOOR, BACK])
    write_obj("ceiling.obj", [CEILING])
    write_obj("front.obj", [FRONT])
    write_obj("blocks.obj", block(SHORT_TOP) + block(TALL_TOP))
    write_obj("red.obj", [RED])
    write_obj("green.obj", [GREEN])
    write_obj("light.obj", [[(343, 548.7, 227), (343, 548.7, 332), (213, 548.7, 332), (213, 548.7, 227)]])
    window = (300, 460, 180, 380)
    write_obj("green-window.obj", green_wall_with_window(*window))

    scene("ceiling-light.xml",
          "The usual Cornell box light, 130×105 just below the ceiling: the baseline the "
          "others are measured against.",
          room(["""    <shape type="obj">
        <string name="filename" value="light.obj"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.936461, 0.740433, 0.705267"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="18.387, 10.9873, 2.75357"/></emitter>
    </shape>"""]))
    scene("spot-dark-room.xml",
          "One narrow spot light (10° cone) from the ceiling; the rest of the room is lit only "
          "by what the small patch reflects.",
          room(["""    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="420, 540, 150" target="420, 0, 150" up="0, 0, 1"/>
        </transform>
        <float name="cutoff_angle" value="5"/>
        <float name="beam_width" value="3.75"/>
        <rgb name="intensity" value="1000000"/>
    </emitter>"""]))
    scene("point-near-wall.xml",
          "A point light 10 units in front of the back wall: the wall near it is lit by "
          "near-singular VPL connections.",
          room([point((278, 274.4, 549.2), "40000")]))
    lights = []
    for i in range(15):
        for j in range(15):
            lights.append(point((100 + i * 356 / 14, 529.8, 100 + j * 360 / 14), "178"))
    scene("many-points.xml",
          "225 dim point lights on a 15×15 grid 19 units below the ceiling, as much light "
          "in all as one point light near a wall.",
          room(lights))
    scene("tiny-area.xml",
          "A 2×2 area light high in the room, tilted 30° down toward the back wall, carrying "
          "the power of the usual 130×105 light (3412× its radiance); the camera sees only its "
          "unlit back, so no sub-pixel emitter dominates the image's energy.",
          room(["""    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="30"/>
            <translate x="278" y="480" z="300"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="62741, 37489, 9395"/></emitter>
    </shape>"""]))
    scene("sun-window.xml",
          "A closed dark room lit by the sun (directional) through one window in the green "
          "wall; the camera is inside.",
          room(["""    <emitter type="directional">
        <vector name="direction" x="1" y="-0.8" z="0.25"/>
        <rgb name="irradiance" value="10"/>
    </emitter>"""], front=True, green_window=window),
          camera=INSIDE_CAMERA)
    scene("indirect-light.xml",
          "The usual light turned to face the ceiling, 48.8 units below it: every surface "
          "the camera sees is lit only indirectly (the camera sees the panel's black back).",
          room(["""    <shape type="rectangle">
        <transform name="to_world">
            <scale x="65" y="52.5"/>
            <rotate x="1" angle="-90"/>
            <translate x="278" y="500" z="279.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="18.387, 10.9873, 2.75357"/></emitter>
    </shape>"""]))
    scene("env-only.xml",
          "The room without ceiling, lit only by a uniform sky (constant environment) "
          "through the open top and front.",
          room(["""    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>"""],
               ceiling=False))


if __name__ == "__main__":
    main()
