#!/usr/bin/env python3
"""Valid seed inputs for the volume fuzzers, one folder per fuzzer: make_seeds.py OUT_DIR.

Written for this project; the malformed corpus (tests/data/malformed) is the other seed set.
"""
import gzip
import os
import struct
import sys
import zlib

out = sys.argv[1]


def put(fuzzer, name, data):
    d = os.path.join(out, fuzzer)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


ramp8 = bytes(range(60))
ramp16 = struct.pack("<60h", *range(-30, 30))

# NRRD
head = "NRRD0004\ntype: {t}\ndimension: 3\nsizes: 3 4 5\n{extra}\n"
put("fuzz_nrrd", "raw_u8.nrrd", head.format(t="uint8", extra="encoding: raw\n").encode() + ramp8)
put("fuzz_nrrd", "gzip_i16.nrrd", head.format(t="short", extra="endian: little\nencoding: gzip\nspace: LPS\n"
    "space directions: (0,-0.5,0) (2,0,0) (0,0,3)\nspace origin: (1,2,3)\nkinds: domain domain domain\n"
    "content: seed\nk:=v\n").encode() + gzip.compress(ramp16, mtime=0))
put("fuzz_nrrd", "be_skips.nrrd", head.format(t="int16", extra="endian: big\nencoding: raw\nline skip: 1\n"
    "byte skip: 2\nspacings: 1 nan 2\n").encode() + b"x\n.." + struct.pack(">60h", *range(60)))
put("fuzz_nrrd", "two_d.nrrd", "NRRD0005\ntype: uint8\ndimension: 2\nsizes: 4 3\nencoding: raw\n\n" + "x" * 12)

# MetaImage
mh = "ObjectType = Image\nNDims = 3\nDimSize = 3 4 5\nElementType = {t}\n{extra}ElementDataFile = LOCAL\n"
put("fuzz_metaimage", "local.mha", mh.format(t="MET_UCHAR", extra="ElementSpacing = 1 2 3\nOffset = 1 2 3\n"
    "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nAnatomicalOrientation = RAI\n").encode() + ramp8)
put("fuzz_metaimage", "zlib.mha", mh.format(t="MET_SHORT", extra="BinaryData = True\nBinaryDataByteOrderMSB = False\n"
    "CompressedData = True\n").encode() + zlib.compress(ramp16))
put("fuzz_metaimage", "msb.mha", mh.format(t="MET_USHORT", extra="ElementByteOrderMSB = True\nHeaderSize = 2\n").encode()
    + b".." + struct.pack(">60H", *range(60)))


# NIfTI-1
def nifti(endian="<", datatype=2, bitpix=8, sform=False, qform=False):
    h = bytearray(348)
    struct.pack_into(endian + "i", h, 0, 348)
    struct.pack_into(endian + "8h", h, 40, 3, 3, 4, 5, 1, 1, 1, 1)
    struct.pack_into(endian + "hh", h, 70, datatype, bitpix)
    struct.pack_into(endian + "8f", h, 76, -1 if qform else 1, 0.5, 2, 3, 1, 1, 1, 1)
    struct.pack_into(endian + "f", h, 108, 352)
    struct.pack_into(endian + "ff", h, 112, 2.0, -1.0)  # scl_slope, scl_inter
    h[123] = 2  # xyzt_units: mm
    struct.pack_into(endian + "hh", h, 252, 1 if qform else 0, 1 if sform else 0)
    struct.pack_into(endian + "6f", h, 256, 0, 0, 0.7071, 1, 2, 3)
    struct.pack_into(endian + "12f", h, 280, -0.5, 0, 0, 10, 0, 0, 3, 20, 0, 2, 0, 30)
    h[344:348] = b"n+1\0"
    n = 60 * bitpix // 8
    return bytes(h) + b"\0" * 4 + bytes((i * 7) % 251 for i in range(n))


put("fuzz_nifti", "le_u8.nii", nifti())
put("fuzz_nifti", "be_i16_sform.nii", nifti(">", 4, 16, sform=True))
put("fuzz_nifti", "qform_f32.nii", nifti("<", 16, 32, qform=True))
put("fuzz_nifti", "gz.nii", gzip.compress(nifti("<", 512, 16, sform=True), mtime=0))


# raw: 16 layout bytes (dims, type, flags, header bytes) then the file
def raw(dims, t, flags, header, data):
    return struct.pack("<3iBBBB", *dims, t, flags, header, 0) + data


put("fuzz_raw", "u8.bin", raw((3, 4, 5), 0, 0, 0, ramp8))
put("fuzz_raw", "i16_be_header.bin", raw((3, 4, 5), 3, 1, 4, b"head" + ramp16))
put("fuzz_raw", "gzip.bin", raw((3, 4, 5), 0, 2, 0, gzip.compress(ramp8, mtime=0)))


# TIFF: a minimal uncompressed 4x4 8-bit greyscale page, written by hand.
def tiff(pages=1):
    entries = [(256, 3, 1, 4), (257, 3, 1, 4), (258, 3, 1, 8), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 0), (277, 3, 1, 1), (278, 3, 1, 4), (279, 4, 1, 16)]
    body = bytearray(b"II*\0" + struct.pack("<I", 8))
    for p in range(pages):
        ifd_at = len(body)
        data_at = ifd_at + 2 + 12 * len(entries) + 4
        body += struct.pack("<H", len(entries))
        for tag, typ, cnt, val in entries:
            if tag == 273:
                val = data_at
            fmt = "<HHIHH" if typ == 3 else "<HHII"
            body += struct.pack(fmt, tag, typ, cnt, val, 0) if typ == 3 else struct.pack(fmt, tag, typ, cnt, val)
        next_at = data_at + 16 if p + 1 < pages else 0
        body += struct.pack("<I", next_at)
        body += bytes(range(16 * p, 16 * p + 16))
    return bytes(body)


put("fuzz_tiff", "one_page.tif", tiff(1))
put("fuzz_tiff", "three_pages.tif", tiff(3))


# DICOM: valid slices built by the malformed corpus' own writer (one 8 x 8 u16 slice, one with a
# rescale and two frames stacked at SpacingBetweenSlices).
sys.dont_write_bytecode = True  # no __pycache__ inside the corpus folder
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "malformed-dicom"))
import make_corpus as dicom  # noqa: E402
put("fuzz_dicom", "slice.dcm", dicom.meta() + dicom.slice_elements())
put("fuzz_dicom", "two_frames.dcm", dicom.meta() + dicom.slice_elements(override={
    (0x0018, 0x0088): dicom.element(0x0018, 0x0088, b"DS", "2.5"),
    (0x0028, 0x0008): dicom.element(0x0028, 0x0008, b"IS", "2"),
    (0x0028, 0x1052): dicom.element(0x0028, 0x1052, b"DS", "-1024"),
    (0x0028, 0x1053): dicom.element(0x0028, 0x1053, b"DS", "1"),
    (0x7FE0, 0x0010): dicom.element(0x7FE0, 0x0010, b"OW", bytes(256))}))

# G-code (fuzz_gcode): valid programs over the accepted subset, then the malformed corpus.
put("fuzz_gcode", "pocket.nc", """%
O0042 (POCKET AND BOSS)
(T1 D=6 FLAT END MILL)
N10 G21 G90 G17 G40 G49 G80 G94
N20 T1 M6
N30 S8000 M3 M8
N40 G54 G0 X-5 Y-5 Z10
N50 G43 H1 Z5
N60 G1 Z-1 F200
N70 X25 F600
N80 Y25
N90 G3 X15 Y35 I-10 J0
N100 G2 X5 Y25 R10
N110 G3 X15 Y15 R-10
N120 G2 I5 J0
N130 G1 Z-2 ; a plunge (the line alone would repeat G2 and need a centre)
N140 G1 X-5
N150 G0 Z10
N160 M5 M9
N170 G53 G0 Z0
N180 M30
%
""")
put("fuzz_gcode", "planes_inch.nc", """g20 g91.1
g0 x0 y0 z1
g18 g2 x1 z0 i0.5 k-0.5 f20
g19 g3 y1 z1 j0 k1
g17 g90.1 g3 x0 y0 i0.5 j0.5
g91 g1 x.5 y-.25 z+0.1
g90 g55 x1.
g4 p0.5
g64 p0.001
g61.1
m2
""")
put("fuzz_gcode", "helix.nc", "G21\nG0 X10 Y0 Z0\nG1 F100\nG3 X10 Y0 Z-3 I-10 J0\nG2 X-10 Y0 Z-4 R10\nG2 X10 Y0 R-10.0005\n")
_malformed_gcode = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "malformed-gcode")
for _name in sorted(os.listdir(_malformed_gcode)):
    if _name.endswith(".nc"):
        with open(os.path.join(_malformed_gcode, _name), "rb") as f:
            put("fuzz_gcode", "malformed-" + _name, f.read())


# Environment maps: Radiance RGBE (.hdr) lat-long images, a valid 8 x 4 sky and broken ones
# (not 2:1, a huge header, all black, a truncated scanline).
def rgbe_image(w, h, pixel, truncate=0):
    data = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w) + bytes(pixel) * (w * h)
    return data[: len(data) - truncate] if truncate else data


put("fuzz_environment_map", "sky_8x4.hdr", rgbe_image(8, 4, [128, 140, 200, 128]))
put("fuzz_environment_map", "sky_3x2.hdr", rgbe_image(3, 2, [128, 128, 128, 129]))
put("fuzz_environment_map", "black_4x2.hdr", rgbe_image(4, 2, [0, 0, 0, 0]))
put("fuzz_environment_map", "truncated_8x4.hdr", rgbe_image(8, 4, [100, 100, 100, 130], truncate=9))
put("fuzz_environment_map", "huge.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 200000 +X 400000\n" + bytes(16))
