#!/usr/bin/python3
"""Writes the malformed OpenVDB corpus (tests/data/malformed-vdb) and EXPECTED.tsv.

A valid 16^3 fog volume is written with python3-openvdb, then broken in the ways a reader must
survive: truncations (header, descriptors, grid data), a bad magic number behind a .vdb name,
an unknown version, absurd string lengths, grid counts and offsets, and an absurd bounding box;
then its tree: sizes, masks, per-node metadata, chunk and blosc headers that disagree with each
other (tree_layout() walks the valid file's tree independently of voxray's C++ check).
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

def tree_layout(b, L):
    """Offsets inside the valid file's tree (a blosc + active-mask float grid, file version 224):
    after the grid's compression flags, MetaMap and UniformScaleMap transform."""
    pos = L["grid_pos"] + 4
    (count,) = struct.unpack_from("<i", b, pos); pos += 4
    meta = {}
    for _ in range(count):
        (n,) = struct.unpack_from("<I", b, pos); name = b[pos + 4:pos + 4 + n].decode(); pos += 4 + n
        (n,) = struct.unpack_from("<I", b, pos); pos += 4 + n
        (size,) = struct.unpack_from("<I", b, pos)
        meta[name] = pos          # where the value's size is
        pos += 4 + size
    (n,) = struct.unpack_from("<I", b, pos)
    assert b[pos + 4:pos + 4 + n] == b"UniformScaleMap"
    map_type_at = pos
    pos += 4 + n + 120
    t = dict(meta=meta, map_type_at=map_type_at, tree_pos=pos)
    pos += 4 + 4                  # buffer count, background
    t["root_counts_at"] = pos
    tiles, children = struct.unpack_from("<II", b, pos); pos += 8
    assert (tiles, children) == (0, 1), (tiles, children)
    t["child_coord_at"] = pos
    pos += 12
    def values(pos, key):
        t.setdefault(key, pos)    # the first node's metadata byte
        m = b[pos]; pos += 1
        assert m in (0, 6), m     # the valid grid has no inactive values to store
        (size,) = struct.unpack_from("<q", b, pos)
        t.setdefault(key + "_chunk", pos)
        return pos + 8 + (size if size > 0 else -size)
    def popcount(words):
        return sum(bin(w).count("1") for w in words)
    pos += 4096 * 2               # upper node masks
    pos = values(pos, "upper_meta")
    t["lower_child_mask_at"] = pos
    lower_child = struct.unpack_from("<64Q", b, pos)
    assert not lower_child[63] >> 63      # the last leaf slot is free (the extra-leaf case)
    pos += 512 * 2
    pos = values(pos, "lower_meta")
    leaves = popcount(lower_child)
    t["first_leaf_mask_at"] = pos
    pos += 64 * leaves
    assert pos == L["block_pos"], (pos, L["block_pos"])
    t["first_buffer_mask_at"] = pos
    pos += 64
    t["first_leaf_meta_at"] = pos
    t["first_leaf_chunk_at"] = pos + 1
    t["leaves"] = leaves
    return t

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
    # The tree (vdb_tree_check.cpp). The first: what libFuzzer found, a leaf's uncompressed
    # chunk claiming more bytes than the leaf holds (OpenVDB 10 copies them into its buffer).
    T = tree_layout(good, L)
    case("leaf-chunk-overflow.vdb", put(good, T["first_leaf_chunk_at"], "<q", -100000),
         "an uncompressed chunk of 100000 bytes")
    chunk = T["first_leaf_chunk_at"] + 8
    case("blosc-nbytes-wrong.vdb", put(good, chunk + 4, "<I", 4096), "whose header says")
    case("blosc-cbytes-wrong.vdb", put(good, chunk + 12, "<I", 1 << 30), "whose header says")
    case("chunk-past-file.vdb", put(good, T["first_leaf_chunk_at"], "<q", 1 << 40), "left in the file")
    case("bad-node-metadata.vdb", put(good, T["upper_meta"], "<B", 240), "per-node compression metadata 240")
    case("absurd-root-children.vdb", put(good, T["root_counts_at"], "<II", 0, 0x7fffffff), "root claims")
    case("unaligned-root-child.vdb", put(good, T["child_coord_at"], "<i", 17), "not a multiple of 4096")
    # The first leaf (origin 0,0,0) has no active voxel at x = 0: its first mask word is 0.
    assert struct.unpack_from("<Q", good, T["first_buffer_mask_at"]) == (0,)
    case("buffer-mask-disagrees.vdb", put(good, T["first_buffer_mask_at"], "<Q", 2**64 - 1), "in the buffers has")
    # One more child bit in the lower node: one more leaf mask read, past the topology's end.
    last = T["lower_child_mask_at"] + 63 * 8
    (w,) = struct.unpack_from("<Q", good, last)
    case("extra-leaf-in-topology.vdb", put(good, last, "<Q", w | (1 << 63)), "its tree's topology ends")
    case("vec3i-metadata-short.vdb", put(good, T["meta"]["file_bbox_min"], "<I", 8), "a vec3i takes 12")
    case("unknown-map-type.vdb", good[:T["map_type_at"] + 4] + b"UniformScaleMaq" + good[T["map_type_at"] + 19:],
         "unknown transform map type")
    case("version-221.vdb", put(good, 8, "<I", 221), "file format version 221")
    # Kept, not written here: inputs the fuzzer found (the first overflowed a heap buffer inside
    # OpenVDB 10's bloscFromStream before voxray checked the tree).
    cases.append(("fuzz-blosc-from-stream-overflow.vdb", "per-node compression metadata 240"))
    with open(os.path.join(here, "EXPECTED.tsv"), "w") as f:
        f.write("# file\tfragment of the voxray::Error message (make_corpus.py writes this)\n")
        for n, frag in cases:
            f.write(f"{n}\t{frag}\n")
    print("wrote", len(cases), "files; valid file", len(good), "bytes,", L)

main()
