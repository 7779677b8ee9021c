// Reconstruction and gradient estimation on a volume of native type T, at continuous index
// coordinates p (sample centres at integers; valid range [0, dims-1] per axis).
//
// Trilinear reconstruction; central-difference gradient estimated at the voxels and
// interpolated trilinearly to p, so the on-the-fly gradient equals what a precomputed gradient
// volume would give. "Gradient" here is the direction of increasing value (grad f); the
// outward normal of material is its negation (see shading/blinn_phong.h). The seed prints its
// difference operators as f(x) - f(x+1), i.e. -grad f (docs/seed-readings.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "voxray/core/math.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

struct SamplingData {};

template <class T>
class Sampler {
public:
    explicit Sampler(const Volume& v, const SamplingDesc& desc = {}, const SamplingData* data = nullptr)
        : m_data(v.data<T>()), m_nx(v.dims().x), m_ny(v.dims().y), m_nz(v.dims().z),
          m_sy(size_t(v.dims().x)), m_sz(size_t(v.dims().x) * size_t(v.dims().y)) {}

    float voxel(int i, int j, int k) const { return float(m_data[size_t(k) * m_sz + size_t(j) * m_sy + size_t(i)]); }

    // Trilinear value at p. p is clamped to the grid, so callers may pass points on its faces.
    float value(const Vec3f& p) const {
        Corner c = corner(p);
        const T* d = m_data + c.base;
        auto at = [&](size_t o) { return float(d[o]); };
        float c00 = lerp(at(0), at(c.dx), c.f.x);
        float c10 = lerp(at(c.dy), at(c.dy + c.dx), c.f.x);
        float c01 = lerp(at(c.dz), at(c.dz + c.dx), c.f.x);
        float c11 = lerp(at(c.dz + c.dy), at(c.dz + c.dy + c.dx), c.f.x);
        return lerp(lerp(c00, c10, c.f.y), lerp(c01, c11, c.f.y), c.f.z);
    }

    // Central-difference gradient at voxel (i,j,k) in index units (value per voxel). At the
    // grid faces it falls back to the one-sided difference, so constant data gives exactly 0.
    Vec3f voxel_gradient(int i, int j, int k) const {
        return Vec3f(diff(i, m_nx, [&](int a) { return voxel(a, j, k); }),
                     diff(j, m_ny, [&](int a) { return voxel(i, a, k); }),
                     diff(k, m_nz, [&](int a) { return voxel(i, j, a); }));
    }

    // The voxel gradients interpolated trilinearly to p.
    Vec3f gradient(const Vec3f& p) const {
        Corner c = corner(p);
        // Away from the faces every central difference has both neighbours: no branches.
        if (c.i >= 1 && c.i + 2 < m_nx && c.j >= 1 && c.j + 2 < m_ny && c.k >= 1 && c.k + 2 < m_nz)
            return interior_gradient(c);
        const int i0 = c.i, j0 = c.j, k0 = c.k;
        const int i1 = i0 + (c.dx ? 1 : 0), j1 = j0 + (c.dy ? 1 : 0), k1 = k0 + (c.dz ? 1 : 0);
        Vec3f g000 = voxel_gradient(i0, j0, k0), g100 = voxel_gradient(i1, j0, k0);
        Vec3f g010 = voxel_gradient(i0, j1, k0), g110 = voxel_gradient(i1, j1, k0);
        Vec3f g001 = voxel_gradient(i0, j0, k1), g101 = voxel_gradient(i1, j0, k1);
        Vec3f g011 = voxel_gradient(i0, j1, k1), g111 = voxel_gradient(i1, j1, k1);
        Vec3f a = glm::mix(glm::mix(g000, g100, c.f.x), glm::mix(g010, g110, c.f.x), c.f.y);
        Vec3f b = glm::mix(glm::mix(g001, g101, c.f.x), glm::mix(g011, g111, c.f.x), c.f.y);
        return glm::mix(a, b, c.f.z);
    }

private:
    struct Corner;

    // Central differences of the 2x2x2 cell's voxels along one axis (stride `along`), blended
    // along that axis by `f_along` and bilinearly over the other two (offsets o1, o2, weights
    // f1, f2). 4 loads per row, 4 rows.
    float axis_gradient(const T* d, ptrdiff_t along, float f_along, ptrdiff_t o1, float f1, ptrdiff_t o2, float f2) const {
        float g[2][2];
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a) {
                const T* r = d + a * o1 + b * o2;
                const float g0 = 0.5f * (float(r[along]) - float(r[-along]));
                const float g1 = 0.5f * (float(r[2 * along]) - float(r[0]));
                g[b][a] = g0 + f_along * (g1 - g0);
            }
        return lerp(lerp(g[0][0], g[0][1], f1), lerp(g[1][0], g[1][1], f1), f2);
    }

    Vec3f interior_gradient(const Corner& c) const {
        const T* d = m_data + c.base;
        const ptrdiff_t sx = 1, sy = ptrdiff_t(m_sy), sz = ptrdiff_t(m_sz);
        return Vec3f(axis_gradient(d, sx, c.f.x, sy, c.f.y, sz, c.f.z),
                     axis_gradient(d, sy, c.f.y, sx, c.f.x, sz, c.f.z),
                     axis_gradient(d, sz, c.f.z, sx, c.f.x, sy, c.f.y));
    }

    struct Corner {
        int i, j, k;
        size_t base, dx, dy, dz;  // offsets to the +1 neighbours (0 on a one-voxel axis)
        Vec3f f;                  // fractional position in the cell
    };

    static float lerp(float a, float b, float t) { return a + t * (b - a); }

    template <class F>
    static float diff(int a, int n, F&& f) {
        if (n < 2) return 0.f;
        if (a == 0) return f(1) - f(0);
        if (a == n - 1) return f(n - 1) - f(n - 2);
        return 0.5f * (f(a + 1) - f(a - 1));
    }

    Corner corner(const Vec3f& p) const {
        Corner c;
        axis(p.x, m_nx, c.i, c.f.x);
        axis(p.y, m_ny, c.j, c.f.y);
        axis(p.z, m_nz, c.k, c.f.z);
        c.base = size_t(c.k) * m_sz + size_t(c.j) * m_sy + size_t(c.i);
        c.dx = m_nx > 1 ? 1 : 0;
        c.dy = m_ny > 1 ? m_sy : 0;
        c.dz = m_nz > 1 ? m_sz : 0;
        return c;
    }

    // Cell index in [0, n-2] and fraction in [0, 1]; a one-voxel axis has cell 0, fraction 0.
    static void axis(float x, int n, int& cell, float& frac) {
        if (n < 2) { cell = 0; frac = 0.f; return; }
        x = std::clamp(x, 0.f, float(n - 1));
        cell = std::min(int(x), n - 2);
        frac = x - float(cell);
    }

    const T* m_data;
    int m_nx, m_ny, m_nz;
    size_t m_sy, m_sz;
};

}  // namespace voxray
