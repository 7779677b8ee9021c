#!/usr/bin/env python3
"""Writes the malformed DICOM corpus (Python 3 standard library only; deterministic).

Each file is a small Explicit VR Little Endian CT slice that breaks one rule. EXPECTED.tsv gets
one line per file: file<TAB>substring the voxray::Error message must contain.
Run from anywhere: python3 tests/data/malformed-dicom/make_corpus.py
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
LONG_VRS = {b"OB", b"OW", b"OF", b"SQ", b"UT", b"UN"}


def element(group, elem, vr, value):
    if isinstance(value, str):
        value = value.encode()
        if len(value) % 2:
            value += b"\0" if vr == b"UI" else b" "
    if vr in LONG_VRS:
        return struct.pack("<HH2sHI", group, elem, vr, 0, len(value)) + value
    return struct.pack("<HH2sH", group, elem, vr, len(value)) + value


def us(v):
    return struct.pack("<H", v)


def meta(transfer_syntax="1.2.840.10008.1.2.1"):
    body = (element(0x0002, 0x0001, b"OB", b"\0\1")
            + element(0x0002, 0x0002, b"UI", "1.2.840.10008.5.1.4.1.1.2")
            + element(0x0002, 0x0003, b"UI", "1.2.826.0.1.3680043.2.1125.77.1")
            + element(0x0002, 0x0010, b"UI", transfer_syntax))
    return b"\0" * 128 + b"DICM" + element(0x0002, 0x0000, b"UL", struct.pack("<I", len(body))) + body


def slice_elements(rows=8, cols=8, drop=(), override=None):
    """The data set of a valid 8 x 8 u16 slice as (tag, bytes) pairs, in tag order."""
    e = {
        (0x0008, 0x0016): element(0x0008, 0x0016, b"UI", "1.2.840.10008.5.1.4.1.1.2"),
        (0x0008, 0x0018): element(0x0008, 0x0018, b"UI", "1.2.826.0.1.3680043.2.1125.77.1"),
        (0x0008, 0x0060): element(0x0008, 0x0060, b"CS", "CT"),
        (0x0020, 0x000E): element(0x0020, 0x000E, b"UI", "1.2.826.0.1.3680043.2.1125.77"),
        (0x0020, 0x0032): element(0x0020, 0x0032, b"DS", "0\\0\\0"),
        (0x0020, 0x0037): element(0x0020, 0x0037, b"DS", "1\\0\\0\\0\\1\\0"),
        (0x0028, 0x0002): element(0x0028, 0x0002, b"US", us(1)),
        (0x0028, 0x0004): element(0x0028, 0x0004, b"CS", "MONOCHROME2"),
        (0x0028, 0x0010): element(0x0028, 0x0010, b"US", us(rows)),
        (0x0028, 0x0011): element(0x0028, 0x0011, b"US", us(cols)),
        (0x0028, 0x0030): element(0x0028, 0x0030, b"DS", "1\\1"),
        (0x0028, 0x0100): element(0x0028, 0x0100, b"US", us(16)),
        (0x0028, 0x0101): element(0x0028, 0x0101, b"US", us(16)),
        (0x0028, 0x0102): element(0x0028, 0x0102, b"US", us(15)),
        (0x0028, 0x0103): element(0x0028, 0x0103, b"US", us(0)),
        (0x7FE0, 0x0010): element(0x7FE0, 0x0010, b"OW", bytes(range(128)) * 1),
    }
    for t in drop:
        del e[t]
    for t, v in (override or {}).items():
        e[t] = v
    return b"".join(e[t] for t in sorted(e))


expected = []


def put(name, data, fragment):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
    expected.append((name, fragment))


def with_element(group, elem, vr, value):
    """A valid slice with one element's value replaced."""
    return meta() + slice_elements(override={(group, elem): element(group, elem, vr, value)})

def main():
    put("garbage-after-preamble.dcm", b"\0" * 128 + b"DICM" + bytes((i * 37 + 11) % 256 for i in range(300)),
        "TransferSyntaxUID (0002,0010) is missing")
    put("garbage-after-meta.dcm", meta() + bytes((i * 37 + 11) % 256 for i in range(300)), "unknown VR")
    put("truncated-pixel-data.dcm", with_element(0x7FE0, 0x0010, b"OW", b"\1\0" * 20), "truncated pixel data")
    put("truncated-file.dcm", (meta() + slice_elements())[:-60], "truncated: element (7FE0,0010) needs 128 bytes")
    put("absurd-dimensions.dcm", meta() + slice_elements(rows=65535, cols=65535), "more than the memory cap")
    put("zero-rows.dcm", meta() + slice_elements(rows=0), "is empty")
    put("missing-rows.dcm", meta() + slice_elements(drop=[(0x0028, 0x0010)]), "Rows (0028,0010) is missing")
    put("missing-position.dcm", meta() + slice_elements(drop=[(0x0020, 0x0032)]),
        "ImagePositionPatient (0020,0032) is missing")
    put("missing-orientation.dcm", meta() + slice_elements(drop=[(0x0020, 0x0037)]),
        "ImageOrientationPatient (0020,0037) is missing")
    put("missing-pixel-spacing.dcm", meta() + slice_elements(drop=[(0x0028, 0x0030)]),
        "PixelSpacing (0028,0030) is missing")
    put("missing-pixel-data.dcm", meta() + slice_elements(drop=[(0x7FE0, 0x0010)]), "PixelData (7FE0,0010)")
    put("parallel-orientation.dcm", with_element(0x0020, 0x0037, b"DS", "1\\0\\0\\1\\0\\0"), "two perpendicular unit vectors")
    put("orientation-five-values.dcm", with_element(0x0020, 0x0037, b"DS", "1\\0\\0\\0\\1"), "has 5 values, needs 6")
    put("pixel-spacing-text.dcm", with_element(0x0028, 0x0030, b"DS", "abc\\1"), "not a list of numbers")
    put("negative-spacing.dcm", with_element(0x0028, 0x0030, b"DS", "-1\\1"), "two positive numbers")
    put("bits-allocated-12.dcm", with_element(0x0028, 0x0100, b"US", us(12)), "BitsAllocated (0028,0100) is 12")
    put("bits-stored-17.dcm", with_element(0x0028, 0x0101, b"US", us(17)), "BitsStored (0028,0101) is 17")
    put("high-bit-wrong.dcm", with_element(0x0028, 0x0102, b"US", us(3)), "HighBit (0028,0102) is 3")
    put("unknown-vr.dcm", meta() + slice_elements(override={
        (0x0008, 0x0060): struct.pack("<HH2sH", 0x0008, 0x0060, b"ZZ", 2) + b"CT"}), "unknown VR 'ZZ'")
    put("length-past-end.dcm", meta() + slice_elements(override={
        (0x0008, 0x103E): struct.pack("<HH2sH", 0x0008, 0x103E, b"LO", 60000) + b"ab"}), "needs 60000 bytes")
    put("out-of-order.dcm", meta() + slice_elements() + element(0x0008, 0x0060, b"CS", "CT"), "out of order")
    put("no-transfer-syntax.dcm", b"\0" * 128 + b"DICM" + element(0x0008, 0x0060, b"CS", "CT"),
        "TransferSyntaxUID (0002,0010) is missing")
    put("rows-three-bytes.dcm", with_element(0x0028, 0x0010, b"US", b"\x08\x00\x00\x00"), "not 2")
    put("colour.dcm", with_element(0x0028, 0x0002, b"US", us(3)), "SamplesPerPixel (0028,0002) is 3")
    put("palette.dcm", with_element(0x0028, 0x0004, b"CS", "PALETTE COLOR"), "PhotometricInterpretation (0028,0004)")
    put("zero-slope.dcm", with_element(0x0028, 0x1053, b"DS", "0"), "RescaleSlope (0028,1053) must be one non-zero")
    put("frames-without-spacing.dcm", with_element(0x0028, 0x0008, b"IS", "2"), "SpacingBetweenSlices (0018,0088)")
    put("frames-absurd.dcm", with_element(0x0028, 0x0008, b"IS", "99999999"), "NumberOfFrames (0028,0008) must be")
    # Found by fuzz_dicom: GDCM asserts inside FileMetaInformation::Read on this UID.
    put("transfer-syntax-not-a-uid.dcm", meta(transfer_syntax="1.NRR2.8D0004\ntype40"), "is not a UID")

    with open(os.path.join(HERE, "EXPECTED.tsv"), "w") as f:
        f.write("# file<TAB>substring of the voxray::Error message (written by make_corpus.py)\n")
        for name, fragment in expected:
            f.write(f"{name}\t{fragment}\n")


if __name__ == "__main__":
    main()
