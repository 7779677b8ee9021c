#include "voxray/colour/spectrum.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "voxray/colour/cie_tables.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr double nm_of_sample(int i) { return Spectrum::kFirstNm + i; }

// Linear interpolation in a CIE table; 0 outside its range.
double table_value(const SpectralTable& table, double nm) {
    if (!(nm >= table.first_nm && nm <= table.last_nm())) return 0.0;
    double t = (nm - table.first_nm) / table.step_nm;
    auto i = static_cast<std::size_t>(t);
    if (i + 1 >= table.values.size()) return table.values.back();
    double f = t - static_cast<double>(i);
    return table.values[i] + f * (table.values[i + 1] - table.values[i]);
}

Spectrum spectrum_from(const SpectralTable& table) {
    std::vector<std::pair<double, double>> pairs;
    for (std::size_t i = 0; i < table.values.size(); ++i) pairs.emplace_back(table.nm_at(i), table.values[i]);
    return Spectrum::from_table(pairs);
}

// The observer sampled once at the spectrum's 1 nm knots, so every tristimulus sum is a dot product.
struct SampledObserver {
    std::array<Vec3d, Spectrum::kCount> cmf;
    SampledObserver() {
        for (int i = 0; i < Spectrum::kCount; ++i) cmf[i] = cie_1931_xyz_bar(nm_of_sample(i));
    }
};

const SampledObserver& observer() {
    static const SampledObserver sampled;
    return sampled;
}

// The integral over [a, b] of the line through (x0, v0) and (x1, v1).
double segment_integral(double x0, double v0, double x1, double v1, double a, double b) {
    double slope = (v1 - v0) / (x1 - x0);
    double va = v0 + slope * (a - x0), vb = v0 + slope * (b - x0);
    return 0.5 * (va + vb) * (b - a);
}

}  // namespace

Spectrum::Spectrum(double constant) { m_samples.fill(constant); }

Spectrum Spectrum::from_table(std::span<const std::pair<double, double>> nm_value) {
    if (nm_value.empty()) throw Error("spectrum table: expected at least one (nm, value) pair, got none");
    for (std::size_t i = 0; i < nm_value.size(); ++i) {
        auto [nm, value] = nm_value[i];
        if (!std::isfinite(nm) || !std::isfinite(value)) {
            std::ostringstream msg;
            msg << "spectrum table: entry " << i << " (" << nm << " nm, " << value << ") is not finite";
            throw Error(msg.str());
        }
        if (i > 0 && !(nm > nm_value[i - 1].first)) {
            std::ostringstream msg;
            msg << "spectrum table: wavelengths must increase strictly, got " << nm_value[i - 1].first
                << " nm then " << nm << " nm at entry " << i;
            throw Error(msg.str());
        }
    }
    Spectrum out;
    std::size_t k = 0;  // the first pair at or beyond the current sample
    for (int i = 0; i < kCount; ++i) {
        double nm = nm_of_sample(i);
        while (k < nm_value.size() && nm_value[k].first < nm) ++k;
        if (k == 0)
            out.m_samples[i] = nm_value.front().second;
        else if (k == nm_value.size())
            out.m_samples[i] = nm_value.back().second;
        else {
            auto [x0, v0] = nm_value[k - 1];
            auto [x1, v1] = nm_value[k];
            out.m_samples[i] = v0 + (nm - x0) / (x1 - x0) * (v1 - v0);
        }
    }
    return out;
}

double Spectrum::operator()(double nm) const {
    if (!(nm >= kFirstNm && nm <= kLastNm)) return 0.0;
    double t = nm - kFirstNm;
    int i = std::min(static_cast<int>(t), kCount - 2);
    double f = t - i;
    return m_samples[i] + f * (m_samples[i + 1] - m_samples[i]);
}

double Spectrum::average(double nm0, double nm1) const {
    if (nm0 > nm1) std::swap(nm0, nm1);
    if (nm0 == nm1) return (*this)(nm0);
    double a = std::max(nm0, double(kFirstNm)), b = std::min(nm1, double(kLastNm));
    double integral = 0.0;
    if (a < b) {
        int first = std::min(static_cast<int>(a - kFirstNm), kCount - 2);
        int last = std::min(static_cast<int>(std::ceil(b - kFirstNm)), kCount - 1);
        for (int i = first; i < last; ++i) {
            double x0 = nm_of_sample(i), x1 = x0 + 1.0;
            integral +=
                segment_integral(x0, m_samples[i], x1, m_samples[i + 1], std::max(a, x0), std::min(b, x1));
        }
    }
    return integral / (nm1 - nm0);
}

double Spectrum::max_value() const { return *std::max_element(m_samples.begin(), m_samples.end()); }

Spectrum& Spectrum::operator*=(double s) {
    for (double& v : m_samples) v *= s;
    return *this;
}

Spectrum& Spectrum::operator*=(const Spectrum& s) {
    for (int i = 0; i < kCount; ++i) m_samples[i] *= s.m_samples[i];
    return *this;
}

Spectrum operator*(Spectrum a, double s) { return a *= s; }
Spectrum operator*(double s, Spectrum a) { return a *= s; }
Spectrum operator*(Spectrum a, const Spectrum& b) { return a *= b; }

const std::vector<std::string>& cie_illuminant_names() {
    static const std::vector<std::string> names{"D50", "D65", "A", "F2"};
    return names;
}

bool parse_cie_illuminant(const std::string& name, CieIlluminant& out) {
    static constexpr CieIlluminant kInOrder[] = {CieIlluminant::D50, CieIlluminant::D65, CieIlluminant::A,
                                                 CieIlluminant::F2};
    const auto& names = cie_illuminant_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) {
            out = kInOrder[i];
            return true;
        }
    return false;
}

Spectrum cie_illuminant(CieIlluminant which) {
    static const std::array<Spectrum, 4> spectra = [] {
        Spectrum f2 = spectrum_from(kCieIlluminantF2);
        f2 *= 100.0 / table_value(kCieIlluminantF2, 560.0);
        return std::array<Spectrum, 4>{spectrum_from(kCieIlluminantD50), spectrum_from(kCieIlluminantD65),
                                       spectrum_from(kCieIlluminantA), f2};
    }();
    return spectra[static_cast<int>(which)];
}

Spectrum blackbody(double kelvin) {
    if (!std::isfinite(kelvin) || kelvin <= 0.0) {
        std::ostringstream msg;
        msg << "blackbody: expected a finite temperature > 0 K, got " << kelvin;
        throw Error(msg.str());
    }
    // hc/k from the exact SI values of h, c and k, in nm K.
    constexpr double kC2NmK = 6.62607015e-34 * 299792458.0 / 1.380649e-23 * 1e9;
    // The 2hc^2 factor drops out with the scale. Working in logarithms and dividing by the
    // largest sample keeps every temperature finite: at 1 K, exp(c2 / (nm T)) overflows and the
    // ratio between 360 and 830 nm is e^-23000, which underflows to 0 as it should.
    auto log_planck = [&](double nm) {
        double u = kC2NmK / (nm * kelvin);
        double log_expm1 = u > 50.0 ? u + std::log1p(-std::exp(-u)) : std::log(std::expm1(u));
        return -5.0 * std::log(nm) - log_expm1;
    };
    std::array<double, Spectrum::kCount> logs;
    for (int i = 0; i < Spectrum::kCount; ++i) logs[i] = log_planck(nm_of_sample(i));
    double log_peak = *std::max_element(logs.begin(), logs.end());
    std::array<std::pair<double, double>, Spectrum::kCount> pairs;
    for (int i = 0; i < Spectrum::kCount; ++i) pairs[i] = {nm_of_sample(i), std::exp(logs[i] - log_peak)};
    return Spectrum::from_table(pairs);
}

Vec3d cie_1931_xyz_bar(double nm) {
    return {table_value(kCie1931XBar, nm), table_value(kCie1931YBar, nm), table_value(kCie1931ZBar, nm)};
}

Vec3d spectrum_to_xyz(const Spectrum& s) {
    const auto& cmf = observer().cmf;
    Vec3d xyz(0.0);
    for (int i = 0; i < Spectrum::kCount; ++i) xyz += s.samples()[i] * cmf[i];
    return xyz;
}

double d65_luminance_integral() {
    static const double integral = spectrum_to_xyz(cie_illuminant(CieIlluminant::D65)).y;
    return integral;
}

Vec3d emission_to_xyz(const Spectrum& s) { return spectrum_to_xyz(s) / d65_luminance_integral(); }

Vec3d reflectance_to_xyz(const Spectrum& r, const Spectrum& illuminant) {
    return spectrum_to_xyz(r * illuminant) / spectrum_to_xyz(illuminant).y;
}

Spectrum normalised_to_unit_luminance(const Spectrum& emitter) {
    double Y = emission_to_xyz(emitter).y;
    if (!std::isfinite(Y) || Y <= 0.0) {
        std::ostringstream msg;
        msg << "normalised_to_unit_luminance: expected a positive, finite luminance, got Y = " << Y;
        throw Error(msg.str());
    }
    return emitter * (1.0 / Y);
}

}  // namespace voxray
