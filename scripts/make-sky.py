#!/usr/bin/env python3
"""Writes scenes/sky/overcast-sun.hdr: a small procedural lat-long sky for the example scenes.

A Radiance RGBE (.hdr) file, 256 x 128, in Blender's equirectangular convention (docs/lights.md):
row 0 is the zenith (+z), the middle row the horizon, u = 0.5 - atan2(d.y, d.x) / (2 pi): the
image centre looks along +x, u = 0.25 along +y.
Sky: a blue zenith fading to a bright hazy horizon, a warm glow around a low sun (the scene's sun
itself is a separate directional light), a dim brown ground. Python's standard library only;
deterministic, so re-running it reproduces the committed file byte for byte.
    python3 scripts/make-sky.py [OUT]
"""
import math
import os
import sys

W, H = 256, 128
SUN_DIR = (0.45, -0.6, 0.66)  # towards the glow, as the scenes' sun


def normalise(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def sky(d):
    sun = normalise(SUN_DIR)
    z = d[2]
    if z < 0.0:  # ground: dim, warm, a little lighter near the horizon
        t = min(1.0, -z * 4.0)
        return tuple(g * (1.0 - 0.5 * t) for g in (0.16, 0.13, 0.10))
    zenith, horizon = (0.18, 0.32, 0.62), (0.85, 0.88, 0.92)
    t = (1.0 - z) ** 3
    base = tuple(zenith[i] + (horizon[i] - zenith[i]) * t for i in range(3))
    c = max(-1.0, min(1.0, sum(d[i] * sun[i] for i in range(3))))
    glow = 2.5 * math.exp((c - 1.0) * 18.0) + 0.35 * math.exp((c - 1.0) * 3.0)
    return tuple(base[i] + glow * (1.0, 0.82, 0.6)[i] for i in range(3))


def rgbe(rgb):
    m = max(rgb)
    if m < 1e-32:
        return bytes(4)
    e = math.frexp(m)[1]
    scale = math.ldexp(1.0, -e) * 256.0
    return bytes([min(255, int(rgb[0] * scale)), min(255, int(rgb[1] * scale)), min(255, int(rgb[2] * scale)), e + 128])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "scenes", "sky", "overcast-sun.hdr")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    rows = []
    for y in range(H):
        theta = math.pi * (y + 0.5) / H  # from the zenith
        row = bytearray()
        for x in range(W):
            phi = 2.0 * math.pi * (0.5 - (x + 0.5) / W)  # = atan2(d.y, d.x)
            d = (math.cos(phi) * math.sin(theta), math.sin(phi) * math.sin(theta), math.cos(theta))
            row += rgbe(sky(d))
        rows.append(bytes(row))
    with open(out, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (H, W))
        for r in rows:
            f.write(r)
    print("wrote", out)


main()
