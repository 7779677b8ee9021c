// Voxelization by rows of rays (seed 003 §3.1). Every voxel lies on exactly one lattice line per
// direction; each line is one ray whose inside spans classify (binary, sdf sign) or cover
// (antialiased) the voxels along it. Lines of one direction touch disjoint voxels, so they run in
// parallel without locks; directions run one after the other.
#include "voxray/voxelize/voxelize.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/csg/csg_solid.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/surface/mesh_span_tracer.h"
#include "voxray/volume/distance_transform.h"

namespace voxray {

namespace {

// The solid's spans along a ray's line overlapping [tmin, tmax], sorted and disjoint.
using LineTracer = std::function<void(const Ray& ray, float tmin, float tmax, std::vector<Span>& out)>;

constexpr int kMaxDirections = 7;
// x, y, z first (antialiased coverage uses those), then the lattice diagonals.
const Vec3i kLatticeDirections[kMaxDirections] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                                  {0, 1, 1}, {1, 0, 1}, {1, 1, 1}};

struct Line {
    Vec3i start;
    int length;  // voxels start + n * dir, 0 <= n < length
};

// Every lattice line of direction v through the grid, by its first voxel (the voxel whose
// predecessor start - v lies outside the grid).
std::vector<Line> lattice_lines(const Vec3i& dims, const Vec3i& v) {
    std::vector<Line> lines;
    auto length_from = [&](const Vec3i& p) {
        int n = std::numeric_limits<int>::max();
        for (int a = 0; a < 3; ++a)
            if (v[a]) n = std::min(n, dims[a] - p[a]);
        return n;
    };
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j) {
            const bool face = (v.z && k == 0) || (v.y && j == 0);
            if (face) {
                for (int i = 0; i < dims.x; ++i) lines.push_back(Line{{i, j, k}, length_from({i, j, k})});
            } else if (v.x) {
                lines.push_back(Line{{0, j, k}, length_from({0, j, k})});
            }
        }
    return lines;
}

size_t linear_index(const Vec3i& dims, const Vec3i& p) {
    return (size_t(p.z) * size_t(dims.y) + size_t(p.y)) * size_t(dims.x) + size_t(p.x);
}

int axis_directions(const VoxelizeOptions& o) { return std::min(o.directions, 3); }

void validate(const VoxelizeOptions& o) {
    if (!(o.spacing > 0.0) || !std::isfinite(o.spacing))
        throw Error("voxelize: spacing must be a positive number of mm, got " + std::to_string(o.spacing));
    if (o.directions < 1 || o.directions > kMaxDirections || o.directions % 2 == 0)
        throw Error("voxelize: directions must be odd, 1..7 (for a majority vote), got " + std::to_string(o.directions));
    if (o.supersample < 1 || o.supersample > 64)
        throw Error("voxelize: supersample must be 1..64 sub-rows per axis, got " + std::to_string(o.supersample));
    if (o.padding < 0) throw Error("voxelize: padding must be >= 0 voxels, got " + std::to_string(o.padding));
    if (!(o.sdf_band >= 0.f)) throw Error("voxelize: sdf band must be >= 0 mm");
}

struct Job {
    const GridGeometry& grid;
    const VoxelizeOptions& options;
    const LineTracer& trace;
    Progress& progress;
    std::atomic<uint64_t>& rays;
};

// Ray along lattice direction v from the centre of voxel `start` (plus a world offset), and the
// t step from one voxel centre to the next.
Ray line_ray(const GridGeometry& g, const Vec3i& start, const Vec3i& v, const Vec3d& offset, float& step) {
    const Vec3d d = g.world_from_index_linear() * Vec3d(v);
    step = float(glm::length(d));
    return Ray{Vec3f(g.world_from_index(Vec3d(start)) + offset), Vec3f(glm::normalize(d))};
}

// A point of the solid's boundary where a row crossed it, with the outward normal there.
struct SurfaceSample {
    Vec3f point;
    Vec3f normal;
};
using SampleSink = tbb::enumerable_thread_specific<std::vector<SurfaceSample>>;

// votes[voxel] += 1 where the voxel centre is inside, for every lattice line of direction v;
// with `samples`, also every boundary crossing inside the grid.
void vote_direction(const Job& job, const Vec3i& v, std::vector<uint8_t>& votes, SampleSink* samples = nullptr) {
    const std::vector<Line> lines = lattice_lines(job.grid.dims, v);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, lines.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
        std::vector<Span> spans;
        std::vector<SurfaceSample>* sink = samples ? &samples->local() : nullptr;
        for (size_t l = r.begin(); l != r.end(); ++l) {
            const Line& line = lines[l];
            float step;
            const Ray ray = line_ray(job.grid, line.start, v, Vec3d(0.0), step);
            job.trace(ray, -step, float(line.length) * step, spans);
            if (sink)
                for (const Span& sp : spans)
                    for (const BoundaryHit& b : {sp.enter, sp.exit})
                        if (std::isfinite(b.t) && b.t >= -step && b.t <= float(line.length) * step)
                            sink->push_back(SurfaceSample{ray.at(b.t), b.normal});
            size_t s = 0;
            for (int n = 0; n < line.length && s < spans.size(); ++n) {
                const float t = float(n) * step;
                while (s < spans.size() && spans[s].exit.t < t) ++s;
                if (s < spans.size() && spans[s].enter.t <= t) ++votes[linear_index(job.grid.dims, line.start + n * v)];
            }
        }
        job.rays.fetch_add(r.size(), std::memory_order_relaxed);
        job.progress.advance(r.size());
    });
}

// cov[voxel] = the fraction of the voxel's cube inside, exact along axis a, sampled by k x k
// sub-rows across it.
void cover_axis(const Job& job, int a, std::vector<float>& cov) {
    const Vec3i v = kLatticeDirections[a];
    const std::vector<Line> lines = lattice_lines(job.grid.dims, v);
    const int k = job.options.supersample;
    const int u = (a + 1) % 3, w = (a + 2) % 3;
    const double h = job.options.spacing;
    const float weight = 1.f / float(k * k);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, lines.size(), 4), [&](const tbb::blocked_range<size_t>& r) {
        std::vector<Span> spans;
        for (size_t l = r.begin(); l != r.end(); ++l) {
            const Line& line = lines[l];
            const size_t base = linear_index(job.grid.dims, line.start);
            const size_t stride = a == 0 ? 1 : a == 1 ? size_t(job.grid.dims.x) : size_t(job.grid.dims.x) * job.grid.dims.y;
            for (int su = 0; su < k; ++su)
                for (int sw = 0; sw < k; ++sw) {
                    Vec3d offset(0.0);
                    offset[u] = ((su + 0.5) / k - 0.5) * h;
                    offset[w] = ((sw + 0.5) / k - 0.5) * h;
                    float step;
                    const Ray ray = line_ray(job.grid, line.start, v, offset, step);
                    const float lo = -0.5f * step, hi = (float(line.length) - 0.5f) * step;
                    job.trace(ray, lo, hi, spans);
                    for (const Span& s : spans) {
                        // Voxel n covers [(n - 1/2) step, (n + 1/2) step].
                        const float t0 = std::max(s.enter.t, lo), t1 = std::min(s.exit.t, hi);
                        if (!(t0 < t1)) continue;
                        const int n0 = std::max(0, int(std::floor(t0 / step + 0.5f)));
                        const int n1 = std::min(line.length - 1, int(std::floor(t1 / step + 0.5f)));
                        for (int n = n0; n <= n1; ++n) {
                            const float c0 = std::max(t0, (float(n) - 0.5f) * step);
                            const float c1 = std::min(t1, (float(n) + 0.5f) * step);
                            if (c1 > c0) cov[base + size_t(n) * stride] += weight * (c1 - c0) / step;
                        }
                    }
                }
        }
        job.rays.fetch_add(r.size() * size_t(k * k), std::memory_order_relaxed);
        job.progress.advance(r.size());
    });
}

// Robust combination of the per-axis coverage estimates, step 1: their mean when they agree
// (within 0.25: they differ only by sub-row sampling), their median when one axis saw something
// the others did not (rows through a hole or a flipped patch).
constexpr float kDisagreement = 0.25f;
float robust_mean(const float* c, int n) {
    if (n == 1) return c[0];
    const float lo = std::min({c[0], c[1], c[2]}), hi = std::max({c[0], c[1], c[2]});
    if (hi - lo <= kDisagreement) return (c[0] + c[1] + c[2]) / 3.f;
    return c[0] + c[1] + c[2] - lo - hi;
}

// Step 2, where the axes agree: the row along axis a is exact where the surface is perpendicular
// to a and errs (by sub-row quantization) as the surface tilts towards it, so weight each axis
// estimate by n_a^2, n the unit gradient of the step-1 field (central differences). A box's faces
// come out exact; a sphere's coverage gets the best axis at every point.
void weight_by_normal(const Vec3i& dims, const std::vector<std::vector<float>>& cov, const std::vector<float>& mean,
                      std::vector<float>& out) {
    tbb::parallel_for(tbb::blocked_range<int>(0, dims.z), [&](const tbb::blocked_range<int>& r) {
        const size_t sx = 1, sy = size_t(dims.x), sz = size_t(dims.x) * dims.y;
        for (int k = r.begin(); k != r.end(); ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    const size_t idx = linear_index(dims, {i, j, k});
                    const float c[3] = {cov[0][idx], cov[1][idx], cov[2][idx]};
                    const float lo = std::min({c[0], c[1], c[2]}), hi = std::max({c[0], c[1], c[2]});
                    out[idx] = mean[idx];
                    if (hi - lo > kDisagreement || hi - lo == 0.f) continue;
                    auto at = [&](int di, int dj, int dk, size_t off, bool plus) {
                        const int ii = i + di, jj = j + dj, kk = k + dk;
                        if (ii < 0 || jj < 0 || kk < 0 || ii >= dims.x || jj >= dims.y || kk >= dims.z) return 0.f;
                        return plus ? mean[idx + off] : mean[idx - off];
                    };
                    const Vec3f g(at(1, 0, 0, sx, true) - at(-1, 0, 0, sx, false),
                                  at(0, 1, 0, sy, true) - at(0, -1, 0, sy, false),
                                  at(0, 0, 1, sz, true) - at(0, 0, -1, sz, false));
                    const float g2 = glm::dot(g, g);
                    if (!(g2 > 0.f)) continue;
                    out[idx] = (g.x * g.x * c[0] + g.y * g.y * c[1] + g.z * g.z * c[2]) / g2;
                }
    });
}

std::string describe(const std::string& what, const VoxelizeOptions& o, float band, bool closest_point) {
    std::ostringstream s;
    s << "voxray voxelize " << what << ": ";
    switch (o.mode) {
        case VoxelizeMode::binary: s << "binary occupancy, 1 = voxel centre inside"; break;
        case VoxelizeMode::antialiased:
            s << "coverage, fraction of the voxel inside" << (o.coverage_u8 ? " x 255" : "") << ", " << o.supersample
              << "x" << o.supersample << " sub-rows";
            break;
        case VoxelizeMode::sdf:
            s << "signed distance in mm, negative inside, clamped to +-" << band << " mm"
              << (closest_point ? "" : ", to the tangent planes at the rows' boundary crossings");
            break;
    }
    s << ", spacing " << o.spacing << " mm, "
      << (o.mode == VoxelizeMode::antialiased ? axis_directions(o) : o.directions) << " directions";
    return s.str();
}

using DistanceQuery = std::function<float(const Vec3f& p, float band)>;  // unsigned, <= band

// Unsigned distance from every voxel centre to the boundary samples the axis rows found, for
// solids without a closest-point query (CSG). The rows through voxel centres along x, y and z
// cross the boundary at least once per h^2 of its area, so the nearest sample lies within about
// h/2 of the true closest point; the distance is then taken to that sample's tangent plane
// (exact for planes, off by ~l^2/(2R) for a surface of curvature radius R and lateral offset l),
// or to the sample itself where the plane's foot point is more than one voxel from it (edges and
// corners, where the tangent plane would underestimate). Values beyond `band` are `band`.
//
// Which sample is "nearest": within kSplatRadius voxels of a sample, the nearest of all samples
// (each sample visits the voxels around it: cost ~ samples x kSplatRadius^3, fixed). Farther
// out, the sample of the nearest sample cell (an exact Euclidean feature transform over the
// cells holding a sample: cost ~ voxels), which is within a voxel of the nearest sample. So the
// cost is linear in the grid and does not grow with the band; splatting to the whole band cost
// samples x band^3 (a 1.2 mm band at 0.05 mm voxels: 51^3 voxels per sample).
constexpr int kSplatRadius = 3;

float sample_distance(const SurfaceSample& s, const Vec3f& p, double h) {
    const Vec3f d = p - s.point;
    const float d2 = glm::dot(d, d);
    const float plane_d = std::abs(glm::dot(d, s.normal));
    const float lateral2 = std::max(0.f, d2 - plane_d * plane_d);
    // Distance to a disc of radius ~h/sqrt(2) around the sample in its tangent plane (the patch
    // of boundary this crossing stands for).
    const float over = std::max(0.f, std::sqrt(lateral2) - 0.71f * float(h));
    return std::min(std::sqrt(d2), std::sqrt(plane_d * plane_d + over * over));
}

void sample_distances(const GridGeometry& grid, float band, SampleSink& sink, Progress& progress, float* out) {
    std::vector<SurfaceSample> samples;
    for (auto& local : sink) samples.insert(samples.end(), local.begin(), local.end());
    const Vec3i dims = grid.dims;
    const double h = grid.spacing.x;
    const int R = std::min(int(std::ceil(band / h)) + 1, kSplatRadius);
    const size_t slice = size_t(dims.x) * dims.y;
    std::vector<std::vector<uint32_t>> by_slice(size_t(dims.z));
    std::vector<Vec3i> cell(samples.size());
    // The feature transform's seeds: each sample cell's sample nearest its centre.
    const bool far = band > float(R * h);
    std::vector<uint32_t> seed(far ? size_t(grid.voxel_count()) : 0, kNoFeature);
    std::vector<float> seed_d2(seed.size(), kInfinity);
    for (size_t s = 0; s < samples.size(); ++s) {
        const Vec3d x = grid.index_from_world(Vec3d(samples[s].point));
        cell[s] = Vec3i(glm::round(x));
        const int k = std::clamp(cell[s].z, 0, dims.z - 1);
        by_slice[size_t(k)].push_back(uint32_t(s));
        if (far) {
            const Vec3i c = glm::clamp(cell[s], Vec3i(0), dims - 1);
            const size_t idx = size_t(c.z) * slice + size_t(c.y) * dims.x + size_t(c.x);
            const Vec3f d = Vec3f(grid.world_from_index(Vec3d(c))) - samples[s].point;
            if (glm::dot(d, d) < seed_d2[idx]) seed_d2[idx] = glm::dot(d, d), seed[idx] = uint32_t(s);
        }
    }
    std::vector<float>().swap(seed_d2);  // freed before the transform allocates
    const std::vector<uint32_t> nearest_cell = far ? euclidean_feature_transform(std::move(seed), dims, grid.spacing) : seed;
    // Beyond the splat: of the samples the voxel's and its six neighbours' nearest cells hold,
    // the nearest (the nearest cell's own sample can be a voxel off the nearest sample).
    const float trusted_d2 = float((R - 0.5) * h * (R - 0.5) * h);
    auto nearest_sample_around = [&](int i, int j, int k, const Vec3f& p) {
        uint32_t chosen = kNoFeature;
        float chosen_d2 = kInfinity;
        const Vec3i around[7] = {{i, j, k}, {i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
        for (const Vec3i& c : around) {
            if (glm::any(glm::lessThan(c, Vec3i(0))) || glm::any(glm::greaterThanEqual(c, dims))) continue;
            const uint32_t s = nearest_cell[size_t(c.z) * slice + size_t(c.y) * dims.x + size_t(c.x)];
            if (s == kNoFeature || s == chosen) continue;
            const Vec3f d = p - samples[s].point;
            if (glm::dot(d, d) < chosen_d2) chosen_d2 = glm::dot(d, d), chosen = s;
        }
        return chosen;
    };
    tbb::parallel_for(tbb::blocked_range<int>(0, dims.z), [&](const tbb::blocked_range<int>& r) {
        std::vector<float> best_d2(slice);
        std::vector<uint32_t> best(slice);
        for (int k = r.begin(); k != r.end(); ++k) {
            std::fill(best_d2.begin(), best_d2.end(), kInfinity);
            for (int kk = std::max(0, k - R); kk <= std::min(dims.z - 1, k + R); ++kk)
                for (uint32_t s : by_slice[size_t(kk)]) {
                    const Vec3i c = cell[s];
                    for (int j = std::max(0, c.y - R); j <= std::min(dims.y - 1, c.y + R); ++j)
                        for (int i = std::max(0, c.x - R); i <= std::min(dims.x - 1, c.x + R); ++i) {
                            const Vec3f d = Vec3f(grid.world_from_index(Vec3d(i, j, k))) - samples[s].point;
                            const float d2 = glm::dot(d, d);
                            const size_t idx = size_t(j) * dims.x + size_t(i);
                            if (d2 < best_d2[idx]) best_d2[idx] = d2, best[idx] = s;
                        }
                }
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    const size_t idx = size_t(j) * dims.x + size_t(i);
                    const Vec3f p(grid.world_from_index(Vec3d(i, j, k)));
                    // The splat's nearest is the nearest of all samples only when it lies within
                    // R - 1/2 voxels (then every sample as near has its cell in the window).
                    uint32_t s = best_d2[idx] < kInfinity ? best[idx] : kNoFeature;
                    if (far && !(best_d2[idx] <= trusted_d2)) {
                        const uint32_t t = nearest_sample_around(i, j, k, p);
                        if (t != kNoFeature && (s == kNoFeature || glm::dot(p - samples[t].point, p - samples[t].point) < best_d2[idx])) s = t;
                    }
                    out[size_t(k) * slice + idx] = s == kNoFeature ? band : std::min(band, sample_distance(samples[s], p, h));
                }
            progress.advance();
        }
    });
}

Volume voxelize(const Bounds3f& bounds, const LineTracer& trace, const DistanceQuery* distance,
                const std::string& what, const VoxelizeOptions& options, VoxelizeStats* stats_out) {
    const auto t_start = std::chrono::steady_clock::now();
    const GridGeometry grid = voxelize_grid(bounds, options);  // validates, checks memory
    const uint64_t count = grid.voxel_count();
    const Vec3i dims = grid.dims;
    const double h = grid.spacing.x;  // options.spacing, or a given grid's one spacing
    const float band = options.sdf_band > 0.f ? options.sdf_band : float(4.0 * h);

    const bool aa = options.mode == VoxelizeMode::antialiased;
    const int ndir = aa ? axis_directions(options) : options.directions;
    uint64_t work = 0;
    for (int d = 0; d < ndir; ++d) work += lattice_lines(dims, kLatticeDirections[d]).size();
    if (options.mode == VoxelizeMode::sdf) work += uint64_t(dims.z);
    Progress progress("voxelize", work, "rows", options.quiet);
    std::atomic<uint64_t> rays{0};
    const Job job{grid, options, trace, progress, rays};

    VoxelizeStats stats;
    stats.dims = dims;
    stats.voxels = count;
    Volume volume;
    if (aa) {
        std::vector<std::vector<float>> cov(ndir);
        for (int a = 0; a < ndir; ++a) {
            cov[a].assign(count, 0.f);
            cover_axis(job, a, cov[a]);
        }
        std::vector<float> combined(count);
        uint64_t disputed = 0;
        for (uint64_t i = 0; i < count; ++i) {
            float c[3];
            for (int a = 0; a < ndir; ++a) c[a] = cov[a][i];
            combined[i] = robust_mean(c, ndir);
            if (ndir == 3 && std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}) > kDisagreement) ++disputed;
        }
        if (ndir == 3) {
            std::vector<float> out(count);
            weight_by_normal(dims, cov, combined, out);
            combined.swap(out);
        }
        cov.clear();
        volume = Volume(grid, options.coverage_u8 ? VoxelType::u8 : VoxelType::f32);
        double sum = 0.0;
        uint64_t inside = 0;
        for (uint64_t i = 0; i < count; ++i) {
            const float value = std::clamp(combined[i], 0.f, 1.f);
            sum += value;
            inside += value >= 0.5f;
            if (options.coverage_u8) volume.data<uint8_t>()[i] = uint8_t(std::lround(255.f * value));
            else volume.data<float>()[i] = value;
        }
        stats.inside_voxels = inside;
        stats.disputed_voxels = disputed;
        stats.inside_volume_mm3 = sum * h * h * h;
    } else {
        std::vector<uint8_t> votes(count, 0);
        SampleSink samples;
        const bool sample_surface = options.mode == VoxelizeMode::sdf && !distance;
        if (sample_surface && band > float(kSplatRadius * h) &&
            voxelize_memory_bytes(grid, options) + count * 8 > options.max_memory_bytes)
            throw Error("voxelize: the signed distance's band beyond " + std::to_string(kSplatRadius) +
                        " voxels needs 8 more bytes per voxel (" + std::to_string((count * 8) >> 20) +
                        " MiB) than the memory limit leaves; use a narrower band or coarser voxels");
        for (int d = 0; d < ndir; ++d)
            vote_direction(job, kLatticeDirections[d], votes, sample_surface && d < 3 ? &samples : nullptr);
        const int majority = ndir / 2 + 1;
        uint64_t inside = 0, disputed = 0;
        for (uint64_t i = 0; i < count; ++i) {
            inside += votes[i] >= majority;
            disputed += votes[i] != 0 && votes[i] != ndir;
        }
        stats.inside_voxels = inside;
        stats.disputed_voxels = disputed;
        const double voxel_mm3 = std::abs(glm::determinant(grid.world_from_index_linear()));
        stats.inside_volume_mm3 = double(inside) * voxel_mm3;
        if (options.mode == VoxelizeMode::binary) {
            volume = Volume(grid, VoxelType::u8);
            uint8_t* out = volume.data<uint8_t>();
            for (uint64_t i = 0; i < count; ++i) out[i] = votes[i] >= majority ? 1 : 0;
        } else {
            volume = Volume(grid, VoxelType::f32);
            float* out = volume.data<float>();
            if (sample_surface) {
                sample_distances(grid, band, samples, progress, out);
                for (uint64_t i = 0; i < count; ++i)
                    if (votes[i] >= majority) out[i] = -out[i];
            } else {
                tbb::parallel_for(tbb::blocked_range<int>(0, dims.z), [&](const tbb::blocked_range<int>& r) {
                    for (int k = r.begin(); k != r.end(); ++k) {
                        for (int j = 0; j < dims.y; ++j)
                            for (int i = 0; i < dims.x; ++i) {
                                const size_t idx = linear_index(dims, {i, j, k});
                                const Vec3f p(grid.world_from_index(Vec3d(i, j, k)));
                                const float d = std::min((*distance)(p, band), band);
                                out[idx] = votes[idx] >= majority ? -d : d;
                            }
                        progress.advance();
                    }
                });
            }
        }
    }
    progress.finish();
    volume.name = what;
    volume.metadata["content"] = describe(what, options, band, distance != nullptr);
    if (options.mode == VoxelizeMode::sdf) volume.value_unit = "mm";
    volume.update_range();
    stats.rays = rays.load();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (stats_out) *stats_out = stats;
    return volume;
}

}  // namespace

uint64_t voxelize_memory_bytes(const GridGeometry& grid, const VoxelizeOptions& o) {
    const uint64_t n = grid.voxel_count();
    switch (o.mode) {
        case VoxelizeMode::binary: return n * 2;  // votes + u8 output
        case VoxelizeMode::sdf: return n * 5;     // votes + f32 output (+ csg_band_bytes for CSG)
        case VoxelizeMode::antialiased: {
            // Per-axis estimates + their combination (+ the normal-weighted one), freed before the
            // output is allocated beside the combination.
            const uint64_t axes = uint64_t(axis_directions(o));
            return std::max(n * 4 * (axes + 1 + (axes == 3 ? 1 : 0)), n * 4 + n * (o.coverage_u8 ? 1 : 4));
        }
    }
    return n;
}

GridGeometry voxelize_grid(const Bounds3f& bounds, const VoxelizeOptions& options) {
    validate(options);
    if (options.grid) {
        const GridGeometry& g = *options.grid;
        // The signed distance's surface samples and band assume one spacing on axis-aligned rows.
        const bool cubic = g.spacing.x == g.spacing.y && g.spacing.x == g.spacing.z && g.direction == Mat3d(1.0);
        if (options.mode == VoxelizeMode::antialiased || (options.mode == VoxelizeMode::sdf && !cubic))
            throw Error(std::string("voxelize: a given grid supports binary mode, and sdf on an axis-aligned grid with one "
                                    "spacing; not ") + voxelize_mode_name(options.mode) + (cubic ? "" : " on this grid"));
        if (voxelize_memory_bytes(g, options) > options.max_memory_bytes)
            throw Error("voxelize: the given grid needs more memory than the limit");
        return g;
    }
    const Vec3f ext = bounds.extent();
    if (bounds.empty() || !std::isfinite(ext.x) || !std::isfinite(ext.y) || !std::isfinite(ext.z))
        throw Error("voxelize: the solid's bounds are empty or not finite");
    const double h = options.spacing;
    GridGeometry g;
    g.spacing = Vec3d(h);
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
        // floor(extent / h) + 2 samples span more than the extent, by at most one voxel, so that
        // (centred) the outermost centres never lie on the bounds: an axis-aligned face whose
        // extent is a multiple of h sits half a voxel from the centres, not in a row's plane.
        const double n = std::floor(double(ext[a]) / h) + 2.0 + 2.0 * options.padding;
        if (n > 1e6) throw Error("voxelize: " + std::to_string(n) + " voxels along one axis at spacing " +
                                 std::to_string(h) + " mm; use a coarser spacing");
        g.dims[a] = int(n);
        total *= n;
        g.origin[a] = double(bounds.center()[a]) - 0.5 * (n - 1.0) * h;
    }
    const uint64_t need = total > 1e18 ? UINT64_MAX : voxelize_memory_bytes(g, options);
    if (need > options.max_memory_bytes) {
        std::ostringstream s;
        s << "voxelize: a " << g.dims.x << "x" << g.dims.y << "x" << g.dims.z << " grid at spacing " << h << " mm needs "
          << double(need) / (1 << 20) << " MiB for " << voxelize_mode_name(options.mode) << ", over the limit of "
          << double(options.max_memory_bytes) / (1 << 20) << " MiB; use a coarser spacing or raise the limit";
        throw Error(s.str());
    }
    return g;
}

Volume voxelize_mesh(const MeshBvh& mesh, const VoxelizeOptions& options, VoxelizeStats* stats) {
    const LineTracer trace = [&mesh](const Ray& ray, float tmin, float tmax, std::vector<Span>& out) {
        mesh_spans(mesh, ray, tmin, tmax, out);
    };
    const DistanceQuery distance = [&mesh](const Vec3f& p, float band) {
        ClosestPoint cp;
        return mesh.closest_point(p, band, cp) ? cp.distance : band;
    };
    const std::string what = mesh.mesh().name.empty() ? std::string("mesh") : mesh.mesh().name;
    if (mesh.mesh().triangles.empty()) throw Error("voxelize: " + what + " has no triangles");
    return voxelize(mesh.bounds(), trace, &distance, what, options, stats);
}

Volume voxelize_csg(const CsgSolid& solid, const VoxelizeOptions& options, VoxelizeStats* stats) {
    const LineTracer trace = [&solid](const Ray& ray, float tmin, float tmax, std::vector<Span>& out) {
        thread_local SpanList list;
        list.clear();
        solid.spans(ray, tmin, tmax, list);
        out.clear();
        for (size_t i = 0; i < list.size(); ++i) out.push_back(list[i]);
    };
    return voxelize(solid.bounds(), trace, nullptr, "CSG solid", options, stats);
}

}  // namespace voxray
