#!/usr/bin/env python3
"""Writes scenes/csg-plate.toml from ../shared/tools/csg50.pov (a box minus 49 cylinders).

POV-Ray's coordinates are left-handed (x right, y up, z into the screen); voxray's are
right-handed, so x is mirrored to give the same picture. POV's light_source is a point light;
its default finish has ambient 0.1 and the pigment's diffuse is 0.8.
usage: scripts/pov-csg50-to-scene.py ../shared/tools/csg50.pov > scenes/csg-plate.toml
"""
import re
import sys

text = open(sys.argv[1]).read()
vec = r"<\s*([-\d.]+)\s*,\s*([-\d.]+)\s*,\s*([-\d.]+)\s*>"
box = re.search(r"box\s*\{\s*" + vec + r"\s*,\s*" + vec, text)
cyls = re.findall(r"cylinder\s*\{\s*" + vec + r"\s*,\s*" + vec + r"\s*,\s*([-\d.]+)", text)
light = re.search(r"light_source\s*\{\s*" + vec, text)


def mx(x, y, z):  # mirror x: left-handed -> right-handed
    return f"[{-float(x):g}, {float(y):g}, {float(z):g}]"


lo = [float(v) for v in box.groups()[:3]]
hi = [float(v) for v in box.groups()[3:]]
out = [
    "# The CSG plate of ../shared/tools/csg50.pov (box minus 49 cylinders) as a voxray scene,",
    "# written by scripts/pov-csg50-to-scene.py (x mirrored: POV-Ray is left-handed).",
    "# bench/surfaces renders it at 1024x1024 and compares with POV-Ray on the .pov file.",
    "[film]", "width = 512", "height = 512", "",
    "[camera]", 'projection = "orthographic"', "position = [0, 0, -30]", "look_at = [0, 0, 0]",
    "up = [0, 1, 0]", "view_height = 24", "",
    "[[light]]", 'type = "point"', f"position = {mx(*light.groups())}", "",
    "[[light]]", 'type = "ambient"', "intensity = 1", "",
    "[[csg]]", 'name = "plate"',
    "[csg.material]", "color = [0.8, 0.7, 0.5]", "ambient = 0.1", "diffuse = 0.8", "specular = 0", "",
    "[csg.tree]", 'op = "difference"', "children = [",
    f'  {{primitive = "box", min = [{-hi[0]:g}, {lo[1]:g}, {lo[2]:g}], max = [{-lo[0]:g}, {hi[1]:g}, {hi[2]:g}]}},',
]
for c in cyls:
    out.append(f'  {{primitive = "cylinder", p0 = {mx(*c[0:3])}, p1 = {mx(*c[3:6])}, radius = {float(c[6]):g}}},')
out.append("]")
print("\n".join(out))
