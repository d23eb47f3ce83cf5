#!/usr/bin/env python3
"""Writes the participating-media scene set of MEDIA.md §6 beside itself:
the fog box lit by a spot through slats (HG g = 0, 0.5, 0.9, and RGB
extinction), the smoke plume from a procedural .vol, and the cloth slab
(a woven tile of fibers repeated over a 1 m slab, 1 mm thick). Every file is
committed, so rendering needs no Python; edit this and rerun instead.
  generate.py          the scenes and the CI-sized grid (32 x 64 x 32)
  generate.py --full   also the full-sized grid (96 x 192 x 96, smoke-full.vol)
Units are metres: the box is 0.555 m, like the Cornell box."""
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
S = 0.555  # box size
H = S / 2
WHITE, RED, GREEN = "0.75", "0.63, 0.065, 0.05", "0.14, 0.45, 0.091"


def matrix(u, v, c):
    """A rectangle's to_world: [-1,1]^2 onto c + a u + b v, normal u x v."""
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    ln = math.sqrt(sum(x * x for x in n))
    n = tuple(x / ln for x in n)
    rows = [(u[i], v[i], n[i], c[i]) for i in range(3)] + [(0, 0, 0, 1)]
    return " ".join("{:g}".format(x) for r in rows for x in r)


def rect(u, v, c, bsdf, extra=""):
    return f"""    <shape type="rectangle">
        <transform name="toWorld"><matrix value="{matrix(u, v, c)}"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="{bsdf}"/></bsdf>{extra}
    </shape>
"""


def cube(half, degrees, centre, bsdf=WHITE):
    return f"""    <shape type="cube">
        <transform name="toWorld"><scale x="{half[0]:g}" y="{half[1]:g}" z="{half[2]:g}"/>
            <rotate y="1" angle="{degrees:g}"/><translate x="{centre[0]:g}" y="{centre[1]:g}" z="{centre[2]:g}"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="{bsdf}"/></bsdf>
    </shape>
"""


def room(blocks=True):
    walls = (rect((H, 0, 0), (0, 0, -H), (H, 0, H), WHITE)        # floor, +y
             + rect((H, 0, 0), (0, 0, H), (H, S, H), WHITE)       # ceiling, -y
             + rect((0, H, 0), (H, 0, 0), (H, H, S), WHITE)       # back, -z
             + rect((0, H, 0), (0, 0, H), (0, H, H), GREEN)       # x = 0, +x
             + rect((0, 0, H), (0, H, 0), (S, H, H), RED))        # x = S, -x
    if blocks:
        walls += cube((0.0825, 0.0825, 0.0825), -17, (0.185, 0.0825, 0.169))
        walls += cube((0.0825, 0.165, 0.0825), 17, (0.368, 0.165, 0.351))
    return walls


def sensor(medium=""):
    return f"""    <sensor type="perspective">
        <float name="fov" value="39.3077"/>
        <string name="fovAxis" value="smaller"/>
        <transform name="toWorld"><lookat origin="{H:g}, 0.273, -0.8" target="{H:g}, 0.273, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
        <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/></film>{medium}
    </sensor>
"""


HEADER = """<?xml version="1.0"?>
<!-- {what}
     Written by generate.py; see README.md. -->
<scene version="0.6.0">
    <default name="spp" value="64"/>
    <default name="res" value="128"/>
    <integrator type="volpath"><integer name="maxDepth" value="-1"/></integrator>
"""

SPOT_FROM, SPOT_TO = (0.45, 0.50, 0.42), (0.16, 0.0, 0.22)


def slats():
    """Three thin bars across the beam, 35 % of the way from the spot."""
    q = [SPOT_FROM[i] + 0.35 * (SPOT_TO[i] - SPOT_FROM[i]) for i in range(3)]
    out = ""
    for k in (-1, 0, 1):
        out += cube((0.07, 0.003, 0.006), 30, (q[0], q[1], q[2] + 0.022 * k), "0.2")
    return out


def fog_box(name, what, sigma_t, g):
    """sigma_t None: the same box without fog (what MEDIA.md's paper-settings
    comparison renders beside the fog)."""
    medium = f"""    <medium type="homogeneous" id="fog">
        <rgb name="sigmaT" value="{sigma_t}"/>
        <float name="albedo" value="0.8"/>
        <phase type="hg"><float name="g" value="{g}"/></phase>
    </medium>
""" if sigma_t else ""
    fog_ref = '\n        <ref id="fog"/>' if sigma_t else ""
    spot = f"""    <emitter type="spot">
        <transform name="toWorld"><lookat origin="{', '.join('%g' % x for x in SPOT_FROM)}" target="{', '.join('%g' % x for x in SPOT_TO)}" up="0, 1, 0"/></transform>
        <float name="cutoffAngle" value="20"/>
        <float name="beamWidth" value="15"/>
        <rgb name="intensity" value="4"/>{fog_ref}
    </emitter>
"""
    xml = (HEADER.format(what=what) + medium + sensor(fog_ref) + room() + slats()
           + spot + "</scene>\n")
    with open(os.path.join(HERE, name), "w") as f:
        f.write(xml)


# The smoke plume's density (MEDIA.md §6): value noise on an integer
# lattice hashed from (i, j, k, seed), 4 octaves of fbm.
def hash01(i, j, k, seed):
    h = (i * 73856093) ^ (j * 19349663) ^ (k * 83492791) ^ (seed * 2654435761)
    h &= 0xFFFFFFFF
    h ^= h >> 16
    h = (h * 0x7FEB352D) & 0xFFFFFFFF
    h ^= h >> 15
    h = (h * 0x846CA68B) & 0xFFFFFFFF
    h ^= h >> 16
    return h / 4294967295.0


def value_noise(x, y, z, seed, wrap=None):
    """Smooth noise on the integer lattice; `wrap` = (nx, ny) makes the
    lattice repeat every nx cells in x and ny in y."""
    i, j, k = math.floor(x), math.floor(y), math.floor(z)
    fx, fy, fz = x - i, y - j, z - k
    sx, sy, sz = (f * f * (3 - 2 * f) for f in (fx, fy, fz))
    v = 0.0
    for c in range(8):
        a, b, d = c & 1, (c >> 1) & 1, (c >> 2) & 1
        w = (sx if a else 1 - sx) * (sy if b else 1 - sy) * (sz if d else 1 - sz)
        li, lj = i + a, j + b
        if wrap:
            li, lj = li % wrap[0], lj % wrap[1]
        v += w * hash01(li, lj, k + d, seed)
    return v


def fbm(x, y, z, seed=7):
    total, amp, norm, f = 0.0, 1.0, 0.0, 1.0
    for _ in range(4):
        total += amp * value_noise(x * f, y * f, z * f, seed)
        norm += amp
        amp *= 0.5
        f *= 2
    return total / norm


PLUME = (0.2, 0.4, 0.2)  # bounding box size
PLUME_AT = (0.29, 0.0, 0.3)  # centre of its base on the floor


def plume_density(x, y, z):
    """Local coordinates: x, z about the axis, y in [0, PLUME_H]."""
    h = PLUME[1]
    r = math.hypot(x - 0.02 * math.sin(6 * y / h), z)
    radius = 0.02 + 0.12 * y / h
    t = y / h
    ramp = min(1.0, t / 0.05) * min(1.0, (1 - t) / 0.2)
    d = math.exp(-(r / radius) ** 2) * max(0.0, ramp) * (0.5 + fbm(12 * x, 12 * y, 12 * z))
    return min(1.0, max(0.0, d))


def write_plume(name, res):
    lo = (PLUME_AT[0] - PLUME[0] / 2, 0.0, PLUME_AT[2] - PLUME[2] / 2)
    hi = (lo[0] + PLUME[0], PLUME[1], lo[2] + PLUME[2])
    data = []
    # Mitsuba 0.6 is vertex-centred: node i at lo + i (hi - lo)/(res - 1).
    for k in range(res[2]):
        z = -PLUME[2] / 2 + k * PLUME[2] / (res[2] - 1)
        for j in range(res[1]):
            y = j * PLUME[1] / (res[1] - 1)
            for i in range(res[0]):
                x = -PLUME[0] / 2 + i * PLUME[0] / (res[0] - 1)
                data.append(plume_density(x, y, z))
    header = b"VOL" + bytes([3]) + struct.pack("<i3ii6f", 1, *res, 1, *lo, *hi)
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(header + struct.pack("<%df" % len(data), *data))
    return lo, hi


def smoke(name, vol, what):
    half = [PLUME[0] / 2, PLUME[1] / 2, PLUME[2] / 2]
    centre = (PLUME_AT[0], PLUME[1] / 2, PLUME_AT[2])
    medium = f"""    <medium type="heterogeneous" id="smoke">
        <volume name="density" type="gridvolume"><string name="filename" value="{vol}"/></volume>
        <volume name="albedo" type="constvolume"><float name="value" value="0.9"/></volume>
        <float name="scale" value="40"/>
    </medium>
"""
    bound = f"""    <shape type="cube">
        <transform name="toWorld"><scale x="{half[0]:g}" y="{half[1]:g}" z="{half[2]:g}"/><translate x="{centre[0]:g}" y="{centre[1]:g}" z="{centre[2]:g}"/></transform>
        <ref name="interior" id="smoke"/>
    </shape>
"""
    light = rect((0.065, 0, 0), (0, 0, 0.0525), (H, S - 0.001, H), "0",
                 '\n        <emitter type="area"><rgb name="radiance" value="30"/></emitter>')
    xml = HEADER.format(what=what) + medium + sensor() + room(blocks=False) + bound + light + "</scene>\n"
    with open(os.path.join(HERE, name), "w") as f:
        f.write(xml)


# The cloth slab (MEDIA.md §6), in millimetres inside the tile: warp yarns
# along x at y = jP, weft yarns along y at x = iP, each an ellipse of
# semi-axes (CLOTH_A across, CLOTH_B up) whose centre line undulates by
# CLOTH_H, opposite at every crossing; the phase step j/3 gives twill ribs.
TILE = (1.5, 1.5, 1.0)          # mm
TILE_RES = (48, 48, 32)
CLOTH_P, CLOTH_H, CLOTH_A, CLOTH_B = 0.5, 0.1, 0.22, 0.1
CLOTH_Z = 0.5                   # the yarn layer's mid-height in the tile
HALO = 1.3                      # the fuzz reaches 1.3 × the ellipse
TWIST = math.radians(30)        # ply twist of the fibers about the yarn axis


def periodic_noise(x, y, z, cells=(6, 6, 4), seed=11):
    """Value noise over the tile whose lattice wraps in x and y: no seams."""
    return value_noise(x / TILE[0] * cells[0], y / TILE[1] * cells[1], z / TILE[2] * cells[2], seed,
                       wrap=cells[:2])


def normalize(v):
    ln = math.sqrt(sum(x * x for x in v))
    return tuple(x / ln for x in v) if ln > 0 else (0.0, 0.0, 0.0)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def yarn_sample(along, across, z, phase, sign):
    """A yarn whose axis runs along `along` at across = 0: (e, T, r) with e
    the point's elliptical distance, T the unit tangent (in the yarn's own
    (along, across, z) frame) and r the unit radial direction."""
    k = 2 * math.pi / (3 * CLOTH_P)
    zc = CLOTH_Z + sign * CLOTH_H * math.cos(k * along - 2 * math.pi * phase)
    slope = -sign * CLOTH_H * k * math.sin(k * along - 2 * math.pi * phase)
    dz = z - zc
    e = math.hypot(across / CLOTH_A, dz / CLOTH_B)
    tangent = normalize((1.0, 0.0, slope))
    radial = (0.0, across, dz)
    dot = sum(radial[i] * tangent[i] for i in range(3))
    radial = normalize(tuple(radial[i] - dot * tangent[i] for i in range(3)))
    return e, tangent, radial


def cloth_voxel(x, y, z):
    """(density, fiber) at a tile point, mm: the nearest yarn's."""
    best = None
    for j in range(-1, 4):   # warp yarns along x, including the neighbours' across the edges
        e, t, r = yarn_sample(x, y - j * CLOTH_P, z, j / 3, +1)
        if best is None or e < best[0]:
            best = (e, t, r)
    for i in range(-1, 4):   # weft yarns along y: the frame (y, x, z) swapped back
        e, t, r = yarn_sample(y, x - i * CLOTH_P, z, i / 3, -1)
        if e < best[0]:
            best = (e, (t[1], t[0], t[2]), (r[1], r[0], r[2]))
    e, t, r = best
    if e > HALO:
        return 0.0, (0.0, 0.0, 0.0)
    if e > 1:
        return 0.05, t  # fuzz: stray fibers along the yarn
    twisted = normalize(tuple(math.cos(TWIST) * t[i] + math.sin(TWIST) * c for i, c in enumerate(cross(t, r))))
    if e < 1e-6:
        twisted = t  # on the axis the radial direction is undefined
    return 0.6 + 0.4 * periodic_noise(x, y, z), twisted


def write_cloth_tile():
    """The tile as two .vol files (uint8 density, float32 orientation),
    cell-centred: voxel (i, j, k) at ((i, j, k) + 0.5) · tile / res."""
    density, orientation = [], []
    for k in range(TILE_RES[2]):
        z = (k + 0.5) * TILE[2] / TILE_RES[2]
        for j in range(TILE_RES[1]):
            y = (j + 0.5) * TILE[1] / TILE_RES[1]
            for i in range(TILE_RES[0]):
                x = (i + 0.5) * TILE[0] / TILE_RES[0]
                d, t = cloth_voxel(x, y, z)
                density.append(min(255, max(0, round(d * 255))))
                orientation.extend(t)
    lo, hi = (0.0, 0.0, 0.0), tuple(v / 1000 for v in TILE)  # metres
    with open(os.path.join(HERE, "cloth-density.vol"), "wb") as f:
        f.write(b"VOL" + bytes([3]) + struct.pack("<i3ii6f", 3, *TILE_RES, 1, *lo, *hi) + bytes(density))
    with open(os.path.join(HERE, "cloth-orientation.vol"), "wb") as f:
        f.write(b"VOL" + bytes([3]) + struct.pack("<i3ii6f", 1, *TILE_RES, 3, *lo, *hi)
                + struct.pack("<%df" % len(orientation), *orientation))


def cloth(name, what):
    """A 1 m slab of the tile, z up, resting 0.5 mm above a diffuse floor,
    lit by a grazing spot and a small area light; the camera close enough
    that a yarn spans pixels."""
    slab_lo, slab_hi = (-0.5, -0.5, 0.0005), (0.5, 0.5, 0.0015)
    tiled = """<volume name="{name}" type="bdlc_tiled">
            <string name="filename" value="{file}"/>
            <point name="min" x="{lo[0]:g}" y="{lo[1]:g}" z="{lo[2]:g}"/>
            <point name="max" x="{hi[0]:g}" y="{hi[1]:g}" z="{hi[2]:g}"/>
            <vector name="tile" x="{t[0]:g}" y="{t[1]:g}" z="{t[2]:g}"/>
            <float name="warp" value="0.0003"/>
            <vector name="warp_wavelength" x="0.017" y="0.013" z="1"/>
        </volume>"""
    t = tuple(v / 1000 for v in TILE)
    medium = f"""    <medium type="heterogeneous" id="cloth">
        {tiled.format(name="density", file="cloth-density.vol", lo=slab_lo, hi=slab_hi, t=t)}
        {tiled.format(name="orientation", file="cloth-orientation.vol", lo=slab_lo, hi=slab_hi, t=t)}
        <volume name="albedo" type="constvolume"><rgb name="value" value="0.95, 0.35, 0.3"/></volume>
        <float name="scale" value="20000"/>
        <phase type="microflake"><float name="stddev" value="0.1"/></phase>
    </medium>
"""
    c = tuple((slab_lo[i] + slab_hi[i]) / 2 for i in range(3))
    h = tuple((slab_hi[i] - slab_lo[i]) / 2 for i in range(3))
    xml = HEADER.format(what=what) + medium + f"""    <sensor type="perspective">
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
        <transform name="toWorld"><scale x="{h[0]:g}" y="{h[1]:g}" z="{h[2]:g}"/><translate x="{c[0]:g}" y="{c[1]:g}" z="{c[2]:g}"/></transform>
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
"""
    with open(os.path.join(HERE, name), "w") as f:
        f.write(xml)


if __name__ == "__main__":
    for name, g in (("fog-box-g0.xml", 0), ("fog-box-g05.xml", 0.5), ("fog-box-g09.xml", 0.9)):
        fog_box(name, f"The fog box: a spot through three slats into fog (sigma_t 1/m, albedo 0.8, HG g = {g}).",
                "1", g)
    fog_box("fog-box-clear.xml", "The fog box without its fog: the same room, slats and spot in vacuum.", None, 0)
    fog_box("fog-box-rgb.xml", "The fog box with RGB extinction (0.6, 1.0, 1.6)/m, HG g = 0.5.",
            "0.6, 1.0, 1.6", 0.5)
    write_plume("smoke.vol", (32, 64, 32))
    smoke("smoke.xml", "smoke.vol", "The smoke plume (32 x 64 x 32 grid, scale 40/m, albedo 0.9) in the box under its light.")
    write_cloth_tile()
    cloth("cloth.xml", "The cloth slab: a woven tile (1.5 x 1.5 x 1 mm, 48 x 48 x 32) of Gaussian fibers "
          "(stddev 0.1, scale 20000/m, albedo 0.95, 0.35, 0.3) tiled and warped over a 1 m slab 1 mm thick.")
    if "--full" in sys.argv:
        write_plume("smoke-full.vol", (96, 192, 96))
        smoke("smoke-full.xml", "smoke-full.vol", "The smoke plume at full size (96 x 192 x 96).")
