#!/usr/bin/env python3
"""Writes the malformed-volume corpus and EXPECTED.tsv (file <TAB> substring of the error).

Every file is small and written from scratch here for voxray (no third-party data).
Re-run from this folder after changing a case:  python3 make_corpus.py
"""
import gzip
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
expected = []


def put(name, data, fragment):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
    if fragment is not None:
        expected.append((name, fragment))


def gz(b):
    # mtime 0 so the corpus is byte-for-byte reproducible
    return gzip.compress(b, mtime=0)


def nrrd(fields, data=b"", attached=True):
    head = "NRRD0004\n" + "".join(f + "\n" for f in fields)
    return head.encode() + (b"\n" + data if attached else b"")


U8 = ["type: uint8", "dimension: 3", "sizes: 4 4 4", "encoding: raw"]
G8 = ["type: uint8", "dimension: 3", "sizes: 4 4 4", "encoding: gzip"]

# --- NRRD ---
put("nrrd_truncated_raw.nrrd", nrrd(U8, b"\0" * 10), "data truncated")
put("nrrd_huge_sizes.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 100000 100000 100000", "encoding: raw"], b"\0" * 64),
    "more than the memory cap")
put("nrrd_overflow_sizes.nrrd", nrrd(["type: float", "dimension: 3", "sizes: 2000000000 2000000000 2000000000",
                                      "endian: little", "encoding: raw"]), "overflow 64 bits")
put("nrrd_too_big_for_int.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 4 4 99999999999", "encoding: raw"]),
    "is larger than 2147483647")
put("nrrd_negative_size.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 4 -4 4", "encoding: raw"]),
    ":4:10: size -4 must be positive")
put("nrrd_zero_size.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 0 4 4", "encoding: raw"]), "size 0 must be positive")
put("nrrd_mismatched_spacings.nrrd", nrrd(U8 + ["spacings: 1 1"], b"\0" * 64), ":6:11: spacings has 2 entries but dimension is 3")
put("nrrd_bad_type.nrrd", nrrd(["type: flaot", "dimension: 3", "sizes: 4 4 4", "encoding: raw"]),
    ":2:7: unknown type 'flaot'; did you mean 'float'?")
put("nrrd_double_type.nrrd", nrrd(["type: double", "dimension: 3", "sizes: 4 4 4", "endian: little", "encoding: raw"]),
    "type 'double' is not supported")
put("nrrd_bad_encoding.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 4 4 4", "encoding: gzipp"]),
    ":5:11: unknown encoding 'gzipp'; did you mean 'gzip'?")
put("nrrd_bzip2_encoding.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 4 4 4", "encoding: bzip2"]),
    "encoding 'bzip2' is not supported")
put("nrrd_bad_gzip.nrrd", nrrd(G8, b"\x1f\x8b\x08\x00" + b"\xff" * 60), "corrupt compressed data")
put("nrrd_short_gzip.nrrd", nrrd(G8, gz(b"\1" * 40)), "decompressed data too short")
put("nrrd_long_gzip.nrrd", nrrd(G8, gz(b"\1" * 100)), "decompressed data too long")
put("nrrd_truncated_gzip.nrrd", nrrd(G8, gz(bytes(range(64)))[:20]), "compressed data ends early")
put("nrrd_missing_data_file.nhdr", nrrd(U8 + ["data file: no_such_file.raw"], attached=False),
    ":6:12: data file '")
put("nrrd_header_only.nrrd", nrrd(U8, attached=False), "data truncated")
put("nrrd_unknown_field.nrrd", nrrd(["type: uint8", "dimension: 3", "sizse: 4 4 4", "encoding: raw"]),
    ":4:1: unknown NRRD field 'sizse'; did you mean 'sizes'?")
put("nrrd_bad_magic.nrrd", "NRRD0009\ntype: uint8\n\n", ":1:1: not a NRRD file")
put("nrrd_empty.nrrd", b"", "not a NRRD file")
put("nrrd_missing_endian.nrrd", nrrd(["type: int16", "dimension: 3", "sizes: 4 4 4", "encoding: raw"], b"\0" * 128),
    "field 'endian' is required for i16 data")
put("nrrd_dimension4.nrrd", nrrd(["type: uint8", "dimension: 4", "sizes: 1 4 4 4", "encoding: raw"]),
    ":3:12: dimension 4 is not supported")
put("nrrd_short_direction.nrrd", nrrd(U8 + ["space: LPS", "space directions: (1,0,0) (0,1) (0,0,1)"]),
    "space direction needs 3 components, got 2")
put("nrrd_zero_direction.nrrd", nrrd(U8 + ["space: RAS", "space directions: (1,0,0) (0,0,0) (0,0,1)"]),
    "must be a finite non-zero vector")
put("nrrd_directions_count.nrrd", nrrd(U8 + ["space: RAS", "space directions: (1,0,0) (0,1,0)"]),
    "space directions has 2 vectors but dimension is 3")
put("nrrd_bad_space.nrrd", nrrd(U8 + ["space: left-right-up"]), "is not a 3-D NRRD space")
put("nrrd_duplicate_field.nrrd", nrrd(U8 + ["type: uint8"]), ":6:1: field 'type' given twice (first on line 2)")
put("nrrd_bad_number.nrrd", nrrd(["type: uint8", "dimension: 3", "sizes: 4 x 4", "encoding: raw"]),
    ":4:10: size must be an integer, got 'x'")
put("nrrd_rgb_kinds.nrrd", nrrd(U8 + ["kinds: RGB-color domain domain"]), "is not a scalar axis")
put("nrrd_bad_pattern.nhdr", nrrd(U8 + ["data file: s%s.raw 1 3 1"], attached=False),
    "must have one %d-style conversion")
put("nrrd_list_uneven.nhdr", nrrd(["type: uint8", "dimension: 3", "sizes: 2 2 2", "encoding: raw",
                                   "data file: LIST", "a.raw", "b.raw", "c.raw"], attached=False),
    "3 data files cannot hold equal shares")
put("nrrd_no_colon.nrrd", nrrd(U8 + ["this line has no colon"]), ":6:1: expected 'field: value'")

# --- MetaImage ---
MHA = ["ObjectType = Image", "NDims = 3", "DimSize = 4 4 4", "ElementType = MET_UCHAR"]


def mha(lines, data=b""):
    return ("\n".join(lines) + "\n").encode() + data


put("mha_truncated.mha", mha(MHA + ["ElementDataFile = LOCAL"], b"\0" * 10), "data truncated")
put("mha_no_data_file.mha", mha(MHA), "'ElementDataFile' is missing")
put("mha_dims_mismatch.mha", mha(["ObjectType = Image", "NDims = 3", "DimSize = 4 4", "ElementType = MET_UCHAR",
                                  "ElementDataFile = LOCAL"]), ":3:11: DimSize has 2 values but NDims is 3")
put("mha_bad_type.mha", mha(["ObjectType = Image", "NDims = 3", "DimSize = 4 4 4", "ElementType = MET_FLOT",
                             "ElementDataFile = LOCAL"]), "unknown ElementType 'MET_FLOT'; did you mean 'MET_FLOAT'?")
put("mha_double.mha", mha(["ObjectType = Image", "NDims = 3", "DimSize = 4 4 4", "ElementType = MET_DOUBLE",
                           "ElementDataFile = LOCAL"]), "ElementType MET_DOUBLE is not supported")
put("mha_channels.mha", mha(MHA + ["ElementNumberOfChannels = 3", "ElementDataFile = LOCAL"], b"\0" * 192),
    "ElementNumberOfChannels 3 is not supported")
put("mhd_missing_raw.mhd", mha(MHA + ["ElementDataFile = missing.raw"]), "does not exist")
put("mha_bad_zlib.mha", mha(MHA + ["CompressedData = True", "ElementDataFile = LOCAL"], b"\x78\x9c" + b"\xff" * 30),
    "corrupt compressed data")
put("mha_huge.mha", mha(["ObjectType = Image", "NDims = 3", "DimSize = 100000 100000 100000", "ElementType = MET_UCHAR",
                         "ElementDataFile = LOCAL"]), "more than the memory cap")
put("mha_typo_key.mha", mha(MHA + ["ElementSpasing = 1 1 1", "ElementDataFile = LOCAL"], b"\0" * 64),
    ":5:1: unknown MetaImage key 'ElementSpasing'; did you mean 'ElementSpacing'?")
put("mha_spacing_count.mha", mha(MHA + ["ElementSpacing = 1 1", "ElementDataFile = LOCAL"], b"\0" * 64),
    "ElementSpacing has 2 values but needs 3")
put("mha_ascii.mha", mha(MHA + ["BinaryData = False", "ElementDataFile = LOCAL"]), "BinaryData = False")
put("mha_ndims4.mha", mha(["ObjectType = Image", "NDims = 4", "DimSize = 4 4 4 4", "ElementType = MET_UCHAR",
                           "ElementDataFile = LOCAL"]), ":2:9: NDims 4 is not supported")
put("mha_negative_dim.mha", mha(["ObjectType = Image", "NDims = 3", "DimSize = 4 -1 4", "ElementType = MET_UCHAR",
                                 "ElementDataFile = LOCAL"]), "DimSize -1 must be positive")
put("mha_singular_matrix.mha", mha(MHA + ["TransformMatrix = 1 0 0 1 0 0 0 0 1", "ElementDataFile = LOCAL"], b"\0" * 64),
    "TransformMatrix is singular")


# --- NIfTI-1 ---
def nifti(dims=(3, 4, 4, 4), datatype=2, bitpix=8, vox_offset=352.0, sizeof_hdr=348, magic=b"n+1\0",
          endian="<", data=None):
    dim = list(dims) + [1] * (8 - len(dims))
    h = bytearray(348)
    struct.pack_into(endian + "i", h, 0, sizeof_hdr)
    struct.pack_into(endian + "8h", h, 40, *dim)
    struct.pack_into(endian + "hh", h, 70, datatype, bitpix)
    struct.pack_into(endian + "8f", h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into(endian + "f", h, 108, vox_offset)
    h[344:348] = magic
    if data is None:
        n = 1
        for d in dims[1:]:
            n *= max(d, 1)
        data = b"\0" * (n * max(bitpix, 8) // 8)
    return bytes(h) + b"\0" * 4 + data


put("nii_wrong_sizeof_hdr.nii", nifti(sizeof_hdr=349), "(byte 0): sizeof_hdr is 349, expected 348")
put("nii_nifti2.nii", nifti(sizeof_hdr=540), "NIfTI-2 is not supported")
put("nii_dim0_8.nii", nifti(dims=(8, 4, 4, 4, 1, 1, 1, 1), data=b"\0" * 64), "(byte 40): dim[0] is 8, must be 1 ... 7")
put("nii_negative_dim.nii", nifti(dims=(3, 4, -4, 4), data=b""), "(byte 44): dim[2] is -4, must be positive")
put("nii_float64.nii", nifti(datatype=64, bitpix=64), "(byte 70): datatype float64 is not supported")
put("nii_rgb24.nii", nifti(datatype=128, bitpix=24), "datatype RGB24 is not supported")
put("nii_unknown_datatype.nii", nifti(datatype=12345, bitpix=8), "unknown datatype 12345")
put("nii_bitpix_mismatch.nii", nifti(datatype=4, bitpix=8), "(byte 72): bitpix 8 does not match datatype i16")
put("nii_truncated_header.nii", nifti()[:100], "file ends inside the 348-byte NIfTI-1 header")
put("nii_truncated_data.nii", nifti()[:352 + 10], "data truncated")
put("nii_bad_vox_offset.nii", nifti(vox_offset=100.0), "(byte 108): vox_offset")
put("nii_bad_magic.nii", nifti(magic=b"abc\0"), "(byte 344): magic is not")
put("nii_huge.nii", nifti(dims=(3, 32767, 32767, 32767), datatype=16, bitpix=32, data=b""), "more than the memory cap")
put("nii_4d.nii", nifti(dims=(4, 4, 4, 4, 3), data=b"\0" * 192), "4-D NIfTI (dim[4] = 3) is not supported")
put("nii_bad_gzip.nii.gz", b"\x1f\x8b\x08\x00\0\0\0\0\0\x03" + b"\xff" * 400, "348-byte NIfTI-1 header")
put("nii_gz_truncated_data.nii.gz", gz(nifti(data=bytes((i * 7) % 251 for i in range(64))))[:-12], "compressed data ends early")
put("nii_big_endian_truncated.nii", nifti(endian=">")[:352 + 5], "data truncated")

# --- other ---
put("tiff_garbage.tif", b"II*\0" + b"\xff" * 60, "cannot read")
put("unknown_format.xyz", b"hello", "cannot tell the volume format")

with open(os.path.join(HERE, "EXPECTED.tsv"), "w") as f:
    f.write("# file\texpected substring of the voxray::Error message (written by make_corpus.py)\n")
    for name, frag in expected:
        f.write(f"{name}\t{frag}\n")
print(f"{len(expected)} malformed files")
