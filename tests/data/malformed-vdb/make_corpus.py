#!/usr/bin/python3
"""Writes the malformed OpenVDB corpus (tests/data/malformed-vdb) and EXPECTED.tsv.

A valid 16^3 fog volume is written with python3-openvdb, then broken in the ways a reader must
survive: truncations (header, descriptors, grid data), a bad magic number behind a .vdb name,
an unknown version, absurd string lengths, grid counts and offsets, and an absurd bounding box.
Every file must give a voxray::Error containing the fragment (tests/unit/io/vdb_corpus_test.cpp).
Usage: /usr/bin/python3 make_corpus.py   (needs python3-openvdb python3-numpy)
"""
import os, struct, tempfile
import numpy as np
import pyopenvdb as vdb

here = os.path.dirname(os.path.abspath(__file__))

def valid_bytes():
    g = vdb.FloatGrid(0.0)
    a = np.zeros((16, 16, 16), np.float32)
    a[3:13, 2:14, 4:12] = np.linspace(0.1, 1.0, 10 * 12 * 8, dtype=np.float32).reshape(10, 12, 8)
    g.copyFromArray(a, ijk=(0, 0, 0), tolerance=0.0)
    g.name = "density"
    g.gridClass = vdb.GridClass.FOG_VOLUME
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, "v.vdb")
        vdb.write(p, grids=[g])
        return open(p, "rb").read()

def layout(b):
    """Offsets of the interesting fields (file version 224 layout)."""
    pos = 8 + 4 + 4 + 4 + 1 + 36          # magic, version, library major/minor, offsets flag, uuid
    (meta_count,) = struct.unpack_from("<i", b, pos)
    assert meta_count == 0, meta_count
    pos += 4
    grid_count_at = pos
    pos += 4
    name_len_at = pos
    (n,) = struct.unpack_from("<I", b, pos); pos += 4 + n
    (n,) = struct.unpack_from("<I", b, pos); pos += 4 + n
    (n,) = struct.unpack_from("<I", b, pos); pos += 4 + n
    offsets_at = pos
    grid_pos, block_pos, end_pos = struct.unpack_from("<qqq", b, pos)
    return dict(grid_count_at=grid_count_at, name_len_at=name_len_at, offsets_at=offsets_at,
                grid_pos=grid_pos, block_pos=block_pos, end_pos=end_pos)

def put(b, at, fmt, *v):
    b = bytearray(b)
    struct.pack_into(fmt, b, at, *v)
    return bytes(b)

def main():
    good = valid_bytes()
    L = layout(good)
    assert L["end_pos"] == len(good), (L, len(good))
    cases = []
    def case(name, data, fragment):
        open(os.path.join(here, name), "wb").write(data)
        cases.append((name, fragment))
    case("empty.vdb", b"", "truncated")
    case("truncated-header.vdb", good[:30], "truncated")
    case("bad-magic.vdb", b"XBDV" + good[4:], "no OpenVDB magic number")
    case("future-version.vdb", put(good, 8, "<I", 999), "file format version 999")
    case("no-grid-offsets.vdb", put(good, 20, "<b", 0), "no grid offsets")
    case("absurd-grid-count.vdb", put(good, L["grid_count_at"], "<i", 0x7fffffff), "grid count")
    case("negative-grid-count.vdb", put(good, L["grid_count_at"], "<i", -5), "grid count")
    case("absurd-name-length.vdb", put(good, L["name_len_at"], "<I", 0xfffffff0), "grid name claims")
    case("truncated-descriptor.vdb", good[:L["offsets_at"] + 10], "truncated")
    case("end-past-file.vdb", put(good, L["offsets_at"] + 16, "<q", len(good) * 1000), "are not ordered")
    case("offsets-reversed.vdb", put(good, L["offsets_at"], "<q", L["block_pos"] + 1), "are not ordered")
    # The grid's data cut short: the descriptor still claims the original end.
    case("truncated-grid-data.vdb", good[:L["block_pos"] + 40], "are not ordered")
    # Truncated grid data with a consistent descriptor: OpenVDB itself must hit the end.
    cut = L["block_pos"] + (L["end_pos"] - L["block_pos"]) // 2
    case("truncated-tree.vdb", put(good[:cut], L["offsets_at"] + 16, "<q", cut), "OpenVDB")
    # The grid's statistics claim a 2^31-wide box (overflow) or a 4096^3 one (memory cap): refused
    # before the tree is read.
    bbox = good.find(b"file_bbox_max")
    assert bbox > 0
    # name, then type name "vec3i" (uint32 length + 5 chars), then uint32 size 12, then 3 int32.
    val = bbox + len("file_bbox_max") + 4 + 5 + 4
    case("absurd-bbox.vdb", put(good, val, "<iii", 0x7fffffff, 0x7fffffff, 0x7fffffff), "overflow 64 bits")
    # 4096^3 floats: 256 GiB, within 64 bits but over any test's memory cap.
    case("huge-bbox.vdb", put(good, val, "<iii", 4095, 4095, 4095), "memory cap")
    with open(os.path.join(here, "EXPECTED.tsv"), "w") as f:
        f.write("# file\tfragment of the voxray::Error message (make_corpus.py writes this)\n")
        for n, frag in cases:
            f.write(f"{n}\t{frag}\n")
    print("wrote", len(cases), "files; valid file", len(good), "bytes,", L)

main()
