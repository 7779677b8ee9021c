#!/usr/bin/python3
"""Checks src/colour/colour_checker_ohta.cpp, the ColorChecker reflectances of N. Ohta (1997) as
tabulated by colour-science (DATA_COLORCHECKER_N_OHTA), against colour-science's published results.

    scripts/check-colour-checker-data.py COLORD_DIR [CPP]

COLORD_DIR is colord-data's share folder (e.g. /usr/share/colord, or /tmp/cd/usr/share/colord after
`apt-get download colord-data && dpkg-deb -x colord-data_*.deb /tmp/cd`); its cmf/CIE1931-2deg-XYZ.cmf
and illuminant/CIE-D65.sp (CGATS text, 5 nm) give the CIE 1931 2-degree observer and D65. CPP
defaults to src/colour/colour_checker_ohta.cpp next to this script. Standard library and numpy.

What it verifies (exit status 1 if any check fails):

1. The C++ table itself: 24 patches, the 24 colour-science names in chart order, 81 reflectances
   each, all in (0, 1).
2. The transcription, against four figures colour-science publishes for its copy of the table,
   by replicating the path colour takes: sd_to_XYZ's default method, ASTM E308, trims the
   observer to 360..780 nm and, for 5 nm data, sums at 5 nm (sd_to_XYZ_integration, the "5 nm
   omission method") after extending the reflectance (and an illuminant that starts at 380 nm)
   to 360 nm with its 380 nm value, k = 100 / sum(S ybar); then XYZ / 100 and XYZ_to_sRGB, which
   applies the IEC 61966-2-1 4-decimal matrix and the sRGB encoding with no adaptation.
   - `convert(SDS_COLOURCHECKERS["ColorChecker N Ohta"]["dark skin"], "Spectral Distribution",
     "sRGB")` = [0.49034776, 0.30185875, 0.23587685] (colour >= 0.4, test_conversion.py and the
     README). That is illuminant E, not D65: the graph calls sd_to_XYZ without an illuminant and
     sd_to_XYZ's default is E. Up to colour 0.3.16 the graph passed D65 (_DEFAULT_ILLUMINANT) and
     the same test expected [0.45675795, 0.30986982, 0.24861924], still the number in
     examples_graph.py for XYZ_to_sRGB(sd_to_XYZ(sd, illuminant=D65) / 100). Both are checked.
   - the same conversion with sd_to_XYZ={"illuminant": FL2}: [0.47924575, 0.31676968, 0.17362725].
   - xy of neutral 5 (.70 D) under D65 (colour's tutorial): [0.31259787, 0.32870029].
   Each must agree to 1e-5 (they agree to about 5e-9). The D65 XYZ and sRGB of every patch under
   this path are printed. These pin dark skin and neutral 5 down; the other 22 patches are
   checked by (1) and were compared value by value with the source when transcribed.
3. XYZ of every patch under D65 integrated over the data's own range 380..780 nm at 5 nm, Y of a
   perfect reflector = 1 (the figures a C++ test can reproduce from the 5 nm CIE tables), printed
   with the difference from (2), which only the 360..375 nm extrapolation causes.
"""

import os
import re
import sys

import numpy as np

NAMES = [
    "dark skin", "light skin", "blue sky", "foliage", "blue flower", "bluish green",
    "orange", "purplish blue", "moderate red", "purple", "yellow green", "orange yellow",
    "blue", "green", "red", "yellow", "magenta", "cyan",
    "white 9.5 (.05 D)", "neutral 8 (.23 D)", "neutral 6.5 (.44 D)", "neutral 5 (.70 D)",
    "neutral 3.5 (1.05 D)", "black 2 (1.5 D)",
]

# colour-science's published results for its copy of the same table (all through sd_to_XYZ's
# ASTM E308 path, i.e. 360..780 nm at 5 nm, then XYZ / 100 and XYZ_to_sRGB):
PUBLISHED_DARK_SKIN_SRGB = [
    # colour <= 0.3.16: the conversion graph passed D65 to sd_to_XYZ; test_conversion.py and
    # examples_graph.py (`XYZ_to_sRGB(sd_to_XYZ(sd, illuminant=SDS_ILLUMINANTS["D65"]) / 100)`).
    ('convert(dark skin, "Spectral Distribution", "sRGB"), colour <= 0.3.16 (D65)', "D65",
     [0.45675795, 0.30986982, 0.24861924]),
    # colour >= 0.4: the graph calls sd_to_XYZ with its own default illuminant, E (no adaptation
    # follows); colour/graph/tests/test_conversion.py and the README.
    ('convert(dark skin, "Spectral Distribution", "sRGB"), colour >= 0.4 (illuminant E)', "E",
     [0.49034776, 0.30185875, 0.23587685]),
    # Same test and README: sd_to_XYZ={"illuminant": SDS_ILLUMINANTS["FL2"]}.
    ('convert(dark skin, ..., sd_to_XYZ={"illuminant": FL2})', "F2",
     [0.47924575, 0.31676968, 0.17362725]),
]
# colour-science's tutorial: XYZ_to_xy(sd_to_XYZ(neutral 5 (.70 D), CIE 1931 2 deg, D65)).
PUBLISHED_NEUTRAL5_XY = ("xy of neutral 5 (.70 D) under D65, colour tutorial",
                         [0.31259787, 0.32870029])

# IEC 61966-2-1:1999, XYZ (D65, Y of white = 1) to linear sRGB, as the standard rounds it.
XYZ_TO_SRGB = np.array([
    [3.2406, -1.5372, -0.4986],
    [-0.9689, 1.8758, 0.0415],
    [0.0557, -0.2040, 1.0570],
])


def read_cgats(path):
    """Returns (wavelengths, rows): the first BEGIN_DATA block of a colord .cmf/.sp file."""
    start = end = None
    rows, in_data = [], False
    with open(path, encoding="ascii") as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "SPECTRAL_START_NM":
                start = float(words[1])
            elif words[0] == "SPECTRAL_END_NM":
                end = float(words[1])
            elif words[0] == "BEGIN_DATA":
                in_data = True
            elif words[0] == "END_DATA":
                if rows:
                    break
                in_data = False
            elif in_data:
                rows.append([float(w) for w in words])
    wavelengths = np.linspace(start, end, len(rows[0]))
    assert np.allclose(np.diff(wavelengths), 5.0), path
    return wavelengths, np.array(rows)


def read_patches(path):
    """Returns [(name, np.array of 81)] from the C++ table."""
    text = open(path, encoding="utf-8").read()
    body = text[text.index("kOhta"):]
    patches = []
    for m in re.finditer(r'\{"([^"]+)",\s*\{\{(.*?)\}\}\}', body, re.S):
        code = re.sub(r"//[^\n]*", "", m.group(2))
        values = [float(v) for v in re.findall(r"([0-9]*\.[0-9]+)f", code)]
        patches.append((m.group(1), np.array(values)))
    return patches


def srgb_encode(linear):
    linear = np.asarray(linear, dtype=float)
    return np.where(linear <= 0.0031308, 12.92 * linear,
                    1.055 * np.abs(linear) ** (1 / 2.4) * np.sign(linear) - 0.055)


def sample(values, first_nm, grid):
    """values (5 nm from first_nm) at the grid; below its first or past its last sample a
    spectrum keeps its end value (colour-science's default constant extrapolation)."""
    idx = np.clip(np.round((grid - first_nm) / 5).astype(int), 0, len(values) - 1)
    return np.asarray(values)[idx]


def xyz(reflectance, cmf, wl_c, illum, wl_i, lo, hi):
    """XYZ of a reflectance (5 nm from 380) under illum, summed at 5 nm over lo..hi nm,
    k such that a perfect reflector has Y = 1."""
    grid = np.arange(lo, hi + 1, 5.0)
    r = sample(reflectance, 380.0, grid)
    c = np.array([sample(row, wl_c[0], grid) for row in cmf])
    s = sample(illum, wl_i[0], grid)
    k = 1.0 / np.sum(s * c[1])
    return k * (c * (s * r)).sum(axis=1)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    colord = sys.argv[1]
    here = os.path.dirname(os.path.abspath(__file__))
    cpp = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
        here, "..", "src", "colour", "colour_checker_ohta.cpp")

    wl_c, cmf = read_cgats(os.path.join(colord, "cmf", "CIE1931-2deg-XYZ.cmf"))
    wl_i, d65 = read_cgats(os.path.join(colord, "illuminant", "CIE-D65.sp"))
    d65 = d65[0]

    failures = []
    patches = read_patches(cpp)
    names = [n for n, _ in patches]
    if names != NAMES:
        failures.append(f"patch names/order differ: {names}")
    for name, r in patches:
        if r.shape != (81,):
            failures.append(f"{name}: {r.shape[0]} values, not 81")
        elif not (np.all(r > 0) and np.all(r < 1)):
            failures.append(f"{name}: a reflectance outside (0, 1)")
    if failures:
        print("\n".join("FAIL " + f for f in failures))
        return 1
    print(f"table: 24 patches x 81 values, names in chart order ({cpp})")

    print("\n(2) colour-science's path (D65, 360..780 nm at 5 nm, R(360..375) = R(380)), sRGB:")
    for name, r in patches:
        XYZ = xyz(r, cmf, wl_c, d65, wl_i, 360, 780)
        rgb = srgb_encode(XYZ_TO_SRGB @ XYZ)
        print(f"  {name:22s} XYZ {XYZ[0]:.8f} {XYZ[1]:.8f} {XYZ[2]:.8f}"
              f"  sRGB {rgb[0]:.8f} {rgb[1]:.8f} {rgb[2]:.8f}")
    print("\n    against colour-science's published figures:")
    by_name = dict(patches)
    wl_f2, f2 = read_cgats(os.path.join(colord, "illuminant", "CIE-F2.sp"))
    flat = np.ones(len(wl_c))
    checks = []
    for label, illum, published in PUBLISHED_DARK_SKIN_SRGB:
        spd = {"D65": (d65, wl_i), "E": (flat, wl_c), "F2": (f2[0], wl_f2)}[illum]
        XYZ = xyz(by_name["dark skin"], cmf, wl_c, spd[0], spd[1], 360, 780)
        checks.append((label, srgb_encode(XYZ_TO_SRGB @ XYZ), np.array(published)))
    XYZ = xyz(by_name["neutral 5 (.70 D)"], cmf, wl_c, d65, wl_i, 360, 780)
    checks.append((PUBLISHED_NEUTRAL5_XY[0], XYZ[:2] / XYZ.sum(), np.array(PUBLISHED_NEUTRAL5_XY[1])))
    for label, ours, published in checks:
        err = np.abs(ours - published).max()
        print(f"    {label}\n      published {published}  here {np.round(ours, 8)}  "
              f"max |diff| {err:.1e}")
        if err > 1e-5:
            failures.append(f"{label}: differs by {err:.2e}")

    print("\n(3) D65, 380..780 nm at 5 nm, Y(perfect white) = 1:")
    for name, r in patches:
        XYZ = xyz(r, cmf, wl_c, d65, wl_i, 380, 780)
        XYZc = xyz(r, cmf, wl_c, d65, wl_i, 360, 780)
        print(f"  {name:22s} XYZ {XYZ[0]:.8f} {XYZ[1]:.8f} {XYZ[2]:.8f}"
              f"  (vs (2): max |diff| {np.abs(XYZ - XYZc).max():.1e})")

    if failures:
        print("\n".join("FAIL " + f for f in failures))
        return 1
    print("\nOK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
