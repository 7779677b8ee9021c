#!/usr/bin/env python3
"""Small valid mesh files, one per format the readers take: make_seeds.py [OUT_DIR].

Written for this project (Python 3 standard library only); deterministic. They seed the fuzz_mesh
fuzzer and show each format at its smallest. The unit tests write their own files.
"""
import gzip
import os
import struct
import sys
import zipfile

out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
os.makedirs(out, exist_ok=True)

# The unit cube: 8 corners, 6 quads counter-clockwise seen from outside.
V = [(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)]
Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
T = [t for q in Q for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def put(name, data):
    with open(os.path.join(out, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def binary_stl(header):
    b = header.ljust(80)[:80].encode() + struct.pack("<I", len(T))
    for t in T:
        b += struct.pack("<12fH", 0, 0, 0, *[c for i in t for c in V[i]], 0)
    return b


def ascii_stl():
    s = "solid cube\n"
    for t in T:
        s += " facet normal 0 0 0\n  outer loop\n"
        s += "".join("   vertex %d %d %d\n" % V[i] for i in t)
        s += "  endloop\n endfacet\nendsolid cube\n" if t == T[-1] else "  endloop\n endfacet\n"
    return s


def ply(fmt):
    head = ("ply\nformat %s 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n" % fmt)
    if fmt == "ascii":
        return head + "".join("%d %d %d 255\n" % v for v in V) + "".join("4 %d %d %d %d\n" % q for q in Q)
    e = "<" if fmt == "binary_little_endian" else ">"
    body = b"".join(struct.pack(e + "3fB", *v, 255) for v in V)
    body += b"".join(struct.pack(e + "B4i", 4, *q) for q in Q)
    return head.encode() + body


def threemf():
    verts = "".join('<vertex x="%d" y="%d" z="%d"/>' % v for v in V)
    tris = "".join('<triangle v1="%d" v2="%d" v3="%d"/>' % t for t in T)
    model = ('<?xml version="1.0" encoding="UTF-8"?>\n'
             '<model unit="millimeter" xml:lang="en-US" '
             'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">'
             '<resources><object id="1" type="model"><mesh><vertices>%s</vertices><triangles>%s</triangles>'
             '</mesh></object></resources><build><item objectid="1" transform="1 0 0 0 1 0 0 0 1 5 0 0"/></build>'
             '</model>\n' % (verts, tris))
    types = ('<?xml version="1.0" encoding="UTF-8"?>\n'
             '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
             '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
             '<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>'
             '</Types>\n')
    rels = ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
            '<Relationship Target="/3D/3dmodel.model" Id="rel0" '
            'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>\n')
    path = os.path.join(out, "cube.3mf")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in (("[Content_Types].xml", types), ("_rels/.rels", rels), ("3D/3dmodel.model", model)):
            z.writestr(zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0)), text, zipfile.ZIP_DEFLATED)


put("cube_binary.stl", binary_stl("binary cube"))
put("cube_solid_header.stl", binary_stl("solid cube, but binary"))
put("cube_ascii.stl", ascii_stl())
put("cube_quads.obj", "# cube\n" + "".join("v %d %d %d\n" % v for v in V) +
    "".join("f %d %d %d %d\n" % tuple(i + 1 for i in q) for q in Q))
put("cube_ascii.ply", ply("ascii"))
put("cube_le.ply", ply("binary_little_endian"))
put("cube_be.ply", ply("binary_big_endian"))
put("cube_binary.stl.gz", gzip.compress(binary_stl("gzipped cube"), mtime=0))
threemf()
