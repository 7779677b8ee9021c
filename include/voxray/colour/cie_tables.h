// The CIE's tabulated colorimetric data, exactly as published, for spectrum.h to build on.
// Source: CIE 015:2004 Colorimetry, 3rd ed. (CIE 1931 standard colorimetric observer, 5 nm; CIE
// standard illuminants D65, D50, A; F2 from CIE 15 Table T.6), values as distributed in
// colord-data 1.4.6 (/usr/share/colord). src/colour/cie_tables.cpp is generated from those files
// by scripts/gen-cie-tables.py and committed, so building needs no colord-data.
#pragma once

#include <cstddef>
#include <span>

namespace voxray {

// Values at first_nm, first_nm + step_nm, ... as the source tabulates them (no resampling).
struct SpectralTable {
    int first_nm = 0;
    int step_nm = 1;
    std::span<const double> values;

    constexpr int last_nm() const { return first_nm + step_nm * (static_cast<int>(values.size()) - 1); }
    constexpr double nm_at(std::size_t i) const { return first_nm + step_nm * static_cast<double>(i); }
};

// CIE 1931 2-degree standard observer, 360..830 nm every 5 nm.
extern const SpectralTable kCie1931XBar;
extern const SpectralTable kCie1931YBar;
extern const SpectralTable kCie1931ZBar;

// Relative spectral power distributions over the range the source tabulates: D65 300..830 every
// 5 nm, D50 and F2 380..780 every 5 nm, A 300..830 every 1 nm. D65, D50 and A are 100 at 560 nm;
// F2 is as CIE 15 Table T.6 prints it (16.16 at 560 nm: the F series is not normalised there).
extern const SpectralTable kCieIlluminantD65;
extern const SpectralTable kCieIlluminantD50;
extern const SpectralTable kCieIlluminantA;
extern const SpectralTable kCieIlluminantF2;

}  // namespace voxray
