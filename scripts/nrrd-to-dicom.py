#!/usr/bin/python3
"""Write an int16 NRRD CT (attached or detached, raw or gzip) as a DICOM CT series, one file per
slice, for trying voxray's DICOM reader on real data (README's one-command look).

  /usr/bin/python3 scripts/nrrd-to-dicom.py IN.nhdr OUT_DIR [--flip-y]

Geometry: ImagePositionPatient / ImageOrientationPatient from the NRRD's space origin and
directions (LPS); --flip-y negates the column direction (world y = -j*sy), for data whose header
mirrors the patient (the InVesalius cranium: its surfaces use y = -j*sy, its anterior lies at +j). Values are stored as they are (RescaleSlope 1, RescaleIntercept 0).
Needs python3-numpy and python3-pydicom (Debian).
"""
import gzip
import os
import sys

import numpy as np
import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

CT_IMAGE_STORAGE = "1.2.840.10008.5.1.4.1.1.2"


def read_nrrd(path):
    with open(path, "rb") as f:
        raw = f.read()
    head, _, rest = raw.partition(b"\n\n")
    fields = {}
    for line in head.decode("latin-1").splitlines()[1:]:
        if line.startswith("#") or ":" not in line:
            continue
        k, v = line.split(":", 1)
        fields[k.strip()] = v.strip()
    if fields.get("type") not in ("int16", "short", "signed short"):
        sys.exit(f"{path}: type {fields.get('type')!r}, only int16 is converted")
    sizes = [int(s) for s in fields["sizes"].split()]
    dirs = [[float(x) for x in d.strip("()").split(",")] for d in fields["space directions"].replace(") (", ")|(").split("|")]
    origin = [float(x) for x in fields.get("space origin", "(0,0,0)").strip("()").split(",")]
    data_file = fields.get("data file")
    payload = open(os.path.join(os.path.dirname(path), data_file), "rb").read() if data_file else rest
    if fields.get("encoding") in ("gzip", "gz"):
        payload = gzip.decompress(payload)
    a = np.frombuffer(payload, dtype="<i2" if fields.get("endian", "little") == "little" else ">i2")
    return a.reshape(sizes[2], sizes[1], sizes[0]), np.array(dirs), np.array(origin)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    flip_y = "--flip-y" in sys.argv
    if len(args) != 2:
        sys.exit(__doc__)
    vol, dirs, origin = read_nrrd(args[0])
    out = args[1]
    os.makedirs(out, exist_ok=True)
    nz, ny, nx = vol.shape
    row_dir, col_dir, slice_dir = dirs[0], dirs[1], dirs[2]
    if flip_y:
        col_dir = -col_dir  # world y = -j sy: the header's frame mirrored
    sx, sy, sz = (np.linalg.norm(d) for d in (row_dir, col_dir, slice_dir))
    study, series, frame = generate_uid(), generate_uid(), generate_uid()
    for k in range(nz):
        meta = FileMetaDataset()
        meta.MediaStorageSOPClassUID = CT_IMAGE_STORAGE
        meta.MediaStorageSOPInstanceUID = generate_uid()
        meta.TransferSyntaxUID = ExplicitVRLittleEndian
        ds = FileDataset(None, {}, file_meta=meta, preamble=b"\0" * 128)
        ds.SOPClassUID = CT_IMAGE_STORAGE
        ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
        ds.Modality = "CT"
        ds.PatientName = "Anonymous"
        ds.PatientID = "0"
        ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID = study, series, frame
        ds.SeriesDescription = os.path.basename(args[0])
        ds.SeriesNumber, ds.InstanceNumber = 1, k + 1
        ds.ImagePositionPatient = [f"{v:.6f}" for v in origin + slice_dir * k]
        ds.ImageOrientationPatient = [f"{v:.6f}" for v in list(row_dir / sx) + list(col_dir / sy)]
        ds.PixelSpacing = [f"{sy:.7f}", f"{sx:.7f}"]  # row spacing, column spacing
        ds.SliceThickness = f"{sz:.6f}"
        ds.Rows, ds.Columns = ny, nx
        ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
        ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
        ds.RescaleSlope, ds.RescaleIntercept = "1", "0"
        ds.PixelData = np.ascontiguousarray(vol[k]).astype("<i2").tobytes()
        ds.is_little_endian, ds.is_implicit_VR = True, False
        ds.save_as(os.path.join(out, f"slice{k:04d}.dcm"), write_like_original=False)
    print(f"wrote {nz} slices of {nx}x{ny} to {out}")


main()
