#!/usr/bin/env python3
"""Writes scenes/mill/pocket-boss.nc: the example program of scenes/mill-pocket-boss.toml.

A 60 x 40 x 15 mm block (top at z = 0) gets a 44 x 32 mm pocket 6 mm deep with a 12 mm boss
in its middle whose top is 1 mm below the block's. Roughing (T1, 6 mm flat) leaves 0.5 mm on
walls and floor in three depth passes; finishing takes the floor with a 4 mm ball end mill (T2)
at 1.5 mm stepover -- scallops R - sqrt(R^2 - s^2/4) = 0.146 mm high -- and the walls, the
boss and its top with a 6 mm flat (T3). The pocket's sharp corners cannot be reached by a round
tool: residue stays there, as on the real part. Deterministic; run it to regenerate the file.
"""
import math
import os

out = os.path.join(os.path.dirname(__file__), "..", "scenes", "mill", "pocket-boss.nc")
lines = []


def g(s):
    lines.append(s)


def fmt(v):
    return ("%.3f" % v).rstrip("0").rstrip(".") if abs(v) > 1e-9 else "0"


def rapid_to(x, y, safe=2.0):
    g("G0 Z%s" % fmt(safe))
    g("G0 X%s Y%s" % (fmt(x), fmt(y)))


def plunge(z, feed=300):
    g("G1 Z%s F%d" % (fmt(z), feed))


BOSS = (30.0, 20.0, 6.0)  # centre x, y and radius


def outside_circle_segments(y, x0, x1, keep_out):
    """The parts of the row y in [x0, x1] outside the circle of radius keep_out round the boss."""
    cx, cy, _ = BOSS
    dy = abs(y - cy)
    if dy >= keep_out:
        return [(x0, x1)]
    half = math.sqrt(keep_out * keep_out - dy * dy)
    segs = []
    if cx - half > x0:
        segs.append((x0, cx - half))
    if cx + half < x1:
        segs.append((cx + half, x1))
    return segs


def zigzag(z, x0, x1, y0, y1, step, keep_out, feed):
    ys = []
    y = y0
    while y < y1 - 1e-9:
        ys.append(y)
        y += step
    ys.append(y1)
    for n, y in enumerate(ys):
        segs = outside_circle_segments(y, x0, x1, keep_out) if keep_out > 0 else [(x0, x1)]
        if n % 2:
            segs = [(b, a) for a, b in reversed(segs)]
        for a, b in segs:
            rapid_to(a, y)
            plunge(z)
            g("G1 X%s F%d" % (fmt(b), feed))


g("%")
g("(voxray example: pocket with a boss -- written by scripts/make-mill-example.py)")
g("G21 G90 G17 G54 ; mm, absolute, XY plane, work offset 1")
g("G0 Z10")

# Roughing: 6 mm flat end mill, 0.5 mm allowance on walls, floor and boss.
g("(T1 roughing, 6 mm flat, stepover 4 mm)")
g("T1 M6")
g("S9000 M3")
r, allow = 3.0, 0.5
x0, x1, y0, y1 = 8 + r + allow, 52 - r - allow, 4 + r + allow, 36 - r - allow
zigzag(-0.5, x0, x1, y0, y1, 4.0, 0.0, 900)  # above the boss top: the whole pocket
for z in (-3.0, -5.5):
    zigzag(z, x0, x1, y0, y1, 4.0, BOSS[2] + allow + r, 900)
    # clean-up contours: the pocket's wall and the boss at the roughing offset
    rapid_to(x0, y0)
    plunge(z)
    g("G1 X%s F900" % fmt(x1))
    g("G1 Y%s" % fmt(y1))
    g("G1 X%s" % fmt(x0))
    g("G1 Y%s" % fmt(y0))
    ring = BOSS[2] + allow + r
    rapid_to(BOSS[0] - ring, BOSS[1])
    plunge(z)
    g("G2 X%s Y%s I%s J0 F900 ; round the boss" % (fmt(BOSS[0] - ring), fmt(BOSS[1]), fmt(ring)))
g("G0 Z10")

# Floor finishing: 4 mm ball end mill, stepover 1.5 mm: scallops.
g("(T2 floor finishing, 4 mm ball, stepover 1.5 mm)")
g("T2 M6")
g("S12000 M3")
rb = 2.0
zigzag(-6.0, 8 + rb, 52 - rb, 4 + rb, 36 - rb, 1.5, BOSS[2] + rb, 1200)
g("G0 Z10")

# Wall, boss and boss-top finishing: 6 mm flat end mill.
g("(T3 wall finishing, 6 mm flat)")
g("T3 M6")
g("S10000 M3")
x0, x1, y0, y1 = 8 + r, 52 - r, 4 + r, 36 - r
rapid_to(x0, y0)
plunge(-6.0)
g("G1 X%s F600" % fmt(x1))
g("G1 Y%s" % fmt(y1))
g("G1 X%s" % fmt(x0))
g("G1 Y%s" % fmt(y0))
ring = BOSS[2] + r
rapid_to(BOSS[0], BOSS[1] - ring)
plunge(-6.0)
g("G3 X%s Y%s I0 J%s F600 ; the boss's side, climb" % (fmt(BOSS[0]), fmt(BOSS[1] - ring), fmt(ring)))
# boss top at z = -1: passes across it
for n, y in enumerate((14.0, 17.0, 20.0, 23.0, 26.0)):
    xa, xb = (BOSS[0] - BOSS[2] - r, BOSS[0] + BOSS[2] + r)
    if n % 2:
        xa, xb = xb, xa
    rapid_to(xa, y)
    plunge(-1.0)
    g("G1 X%s F600" % fmt(xb))
g("G0 Z10")
g("M5")
g("M30")
g("%")

with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
print("%s: %d lines" % (os.path.normpath(out), len(lines)))
