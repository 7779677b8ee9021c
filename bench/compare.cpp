// bench/compare: `voxray compare` end to end, phase by phase, with peak memory.
//   1. synthetic: a 512^3 u16 volume (a blurred sphere phantom, written to NRRD and read back so
//      loading counts) against a ~1M-triangle mesh (the volume's iso-surface from a 256^3
//      version of the same phantom, i.e. another resolution of the same part, with a 0.3 mm
//      bump): load, iso-surface, sampling, both directions, statistics, overlap, regions, report.
//      Target: under 15 s on this 2-core machine.
//   2. real pair (../shared/data, skipped without it): InVesalius's bone STL against the cranium
//      CT at 226 HU -- the measurement (iso-surface, both directions to the sub-voxel surface),
//      against VTK's flying edges on the same CT (measured here when python3-vtk9 is installed)
//      plus CloudCompare's cloud-to-mesh distance for the mesh's vertices (1.1 s on this machine,
//      the figure; CloudCompare is not in Debian 12).
//   3. registration (issue 15): each mesh above moved by a known rigid motion (a turn of
//      (20, -35, 110) degrees and a shift of (7, -4, 12) mm), then --align global: the seconds the
//      alignment takes and the pose error (RMS over the mesh of how far the found alignment puts
//      each vertex from where it was). The synthetic part is a sphere: only its bump pins the
//      turn, so its pose error says how well a nearly symmetric part is found.
// usage: compare [--shared DIR] [--skip-synthetic] [--json]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "voxray/analysis/compare/compare.h"
#include "voxray/analysis/compare/compare_report.h"
#include "voxray/analysis/compare/icp.h"
#include "voxray/core/progress.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/phantom/phantom.h"

using namespace voxray;
namespace fs = std::filesystem;

namespace {

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_phases(const char* name, double load, const CompareResult& r, double report, double total) {
    const auto& s = r.seconds;
    std::printf("%s: %.2f s total, peak %.0f MiB (%zu mesh triangles, %zu iso-surface triangles, %zu + %zu samples)\n", name,
                total, peak_memory_mib(), r.mesh.triangles.size(), r.iso_surface.triangles.size(), r.mesh_samples.size(),
                r.iso_samples.size());
    const std::pair<const char*, double> phases[] = {
        {"load", load},         {"iso-surface", s.iso},          {"indices", s.bvh},
        {"sampling", s.sampling}, {"mesh -> iso", s.mesh_to_iso}, {"iso -> mesh", s.iso_to_mesh},
        {"statistics", s.statistics}, {"overlap", s.overlap},     {"regions", s.regions},
        {"report", report}};
    double sum = 0;
    for (const auto& [phase, sec] : phases) {
        std::printf("    %-12s %6.2f s  %5.1f %%\n", phase, sec, 100.0 * sec / total);
        sum += sec;
    }
    std::printf("    %-12s %6.2f s  %5.1f %%\n", "other", total - sum, 100.0 * (total - sum) / total);
    std::printf("    (iso-surface: marching cubes %.2f s, Newton projection %.2f s)\n", r.iso_stats.seconds_extract,
                r.iso_stats.seconds_project);
}

// The figures a faster measurement must keep (to float rounding): compare them between builds.
void print_statistics(const CompareResult& r) {
    const std::pair<const char*, const DeviationStats*> directions[] = {{"mesh -> iso", &r.mesh_stats},
                                                                        {"iso -> mesh", &r.iso_stats_dev}};
    for (const auto& [name, s] : directions)
        std::printf("    %s: mean %.6f, |mean| %.6f, rms %.6f, p1 %.6f, p50 %.6f, p99 %.6f, min %.6f, max %.6f mm, "
                    "within %.6f, no data %zu\n",
                    name, s->mean, s->mean_abs, s->rms, s->p1, s->p50, s->p99, s->min, s->max, s->within_tolerance,
                    s->outside_volume + s->no_surface);
}

// The bench's known motion: about the mesh's centre, so the shift is what the numbers say.
Mat4d known_motion(const TriangleMesh& mesh) {
    const Vec3d c(mesh.bounds().center());
    const Mat3d r = euler_rotation(Vec3d(20, -35, 110));
    Mat4d m(r);
    m[3] = glm::dvec4(c + Vec3d(7, -4, 12) - r * c, 1.0);
    return m;
}

// Moves `mesh` by the known motion, registers it with --align global and prints the figures.
void bench_registration(const char* name, const Volume& volume, const TriangleMesh& mesh, CompareOptions o) {
    const Mat4d motion = known_motion(mesh);
    TriangleMesh moved = mesh;
    for (Vec3f& p : moved.positions) p = Vec3f(Vec3d(motion * glm::dvec4(Vec3d(p), 1.0)));
    o.align = Alignment::global;
    o.overlap = false;
    const auto t0 = std::chrono::steady_clock::now();
    const CompareResult r = run_compare(volume, moved, o);
    const double total = since(t0);
    double sum = 0;
    for (const Vec3f& p : mesh.positions) {
        const Vec3d back = Vec3d(r.alignment * (motion * glm::dvec4(Vec3d(p), 1.0)));
        sum += glm::dot(back - Vec3d(p), back - Vec3d(p));
    }
    const double rms = std::sqrt(sum / double(mesh.positions.size())), h = volume.geometry().min_spacing();
    std::printf("registration, %s (%zu triangles): alignment %.2f s of %.2f s, pose error RMS %.4f mm (%.4f voxel), %s, "
                "matched %.1f %%, peak %.0f MiB\n",
                name, mesh.triangles.size(), r.seconds.align, total, rms, rms / h, r.registration.ok ? "a fit" : "FAILED",
                100 * r.registration.matched_fraction, peak_memory_mib());
}

PhantomSpec sphere(int n, double spacing) {
    PhantomSpec p;
    p.kind = PhantomKind::sphere;
    p.dims = Vec3i(n);
    p.type = VoxelType::u16;
    p.spacing = Vec3d(spacing);
    p.radius_mm = 0.4 * 512 * 0.1;  // 20.48 mm: the same part at every resolution
    p.blur_mm = 0.15;
    p.material = 1000;
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    std::string shared = std::string(VOXRAY_SOURCE_DIR) + "/../shared";
    bool synthetic = true;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--shared") && i + 1 < argc) shared = argv[++i];
        else if (!std::strcmp(argv[i], "--skip-synthetic")) synthetic = false;
    }
    const fs::path tmp = fs::temp_directory_path() / ("voxray-bench-compare-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    std::printf("bench/compare (2 threads unless TBB says otherwise; figures in one run)\n");

    if (synthetic) {
        // The mesh: the iso-surface of the same phantom at 400^3 / 0.128 mm, with a 0.3 mm bump.
        TriangleMesh mesh;
        {
            const Volume coarse = make_phantom(sphere(400, 512 * 0.1 / 400));
            IsosurfaceOptions io;
            io.iso = 500.f;
            mesh = extract_isosurface(coarse, io);
            const Vec3d axis = glm::normalize(Vec3d(1, 1, 1));
            for (Vec3f& p : mesh.positions) {
                const Vec3d n = glm::normalize(Vec3d(p));
                const double d = glm::length(n - axis) * glm::length(Vec3d(p));
                p = Vec3f(Vec3d(p) + n * (0.3 * std::exp(-0.5 * d * d / 4.0)));
            }
        }
        const std::string path = (tmp / "sphere512.nrrd").string();
        write_nrrd(make_phantom(sphere(512, 0.1)), path, false);  // raw: loading is I/O, not gunzip
        const auto t_all = std::chrono::steady_clock::now();
        auto t0 = std::chrono::steady_clock::now();
        Volume volume = read_volume(path);
        const double load = since(t0);
        CompareOptions o;
        o.iso = 500.0;
        const CompareResult r = run_compare(volume, mesh, o);
        const double peak_measured = peak_memory_mib();
        t0 = std::chrono::steady_clock::now();
        CompareReportInputs in;
        in.volume_path = path;
        in.mesh_path = "<400^3 iso-surface with a bump>";
        in.options = o;
        const CompareReportFiles files = write_compare_report(r, std::move(volume), in, (tmp / "report512").string());
        const double report = since(t0);
        print_phases("512^3 u16 vs 1M-triangle mesh", load, r, report, since(t_all));
        print_statistics(r);
        std::printf("    report: renders %.2f s (four views of the mesh, one over the volume), files %.2f s\n", files.render_seconds,
                    files.write_seconds);
        std::printf("    peak memory: %.0f MiB by the end of the measurement and overlap, %.0f MiB with the report\n", peak_measured,
                    peak_memory_mib());
        std::printf("    verdict %s, Hausdorff %.3f mm, worst region %+.3f mm (the bump is +0.300)\n", r.pass ? "pass" : "fail",
                    r.hausdorff_mm, r.regions.empty() ? 0.0 : r.regions[0].extreme_mm);
        bench_registration("512^3 sphere with a bump vs 1M triangles", read_volume(path), mesh, o);
    }

    const std::string ct = shared + "/data/volumes/invesalius_cranium_ct_256x256x108_int16le.nhdr";
    const std::string stl = shared + "/data/meshes/invesalius_cranium_bone_hu226.stl.gz";
    if (fs::exists(ct) && fs::exists(stl)) {
        auto t0 = std::chrono::steady_clock::now();
        Volume volume = read_volume(ct);
        MeshFile mf = read_mesh(stl);
        for (Vec3f& p : mf.mesh.positions) p.y = -p.y;  // InVesalius writes y negated (SOURCES.md)
        const double load = since(t0);
        CompareOptions o;
        o.iso = 226.0;
        o.overlap = false;  // not part of the peers' figures
        {
            // Start Embree's device first: a process pays it once, whatever it measures.
            auto tiny = std::make_shared<TriangleMesh>();
            tiny->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
            tiny->triangles = {{0, 1, 2}};
            const auto t_dev = std::chrono::steady_clock::now();
            const MeshBvh warm(tiny);
            std::printf("(Embree device start and a 1-triangle BVH: %.3f s, before the timings below)\n", since(t_dev));
        }
        t0 = std::chrono::steady_clock::now();
        const CompareResult r = run_compare(volume, mf.mesh, o);
        const double measure = since(t0);
        print_phases("InVesalius cranium: bone STL vs CT at 226 HU (measurement, no report)", load, r, 0.0, load + measure);
        print_statistics(r);
        // VTK's flying edges on the same CT, in the same run.
        const std::string raw = shared + "/data/volumes/invesalius_cranium_ct_256x256x108_int16le.raw.gz";
        const std::string py = "/usr/bin/python3 - <<'PY'\n"
                               "import gzip, time, numpy as np\n"
                               "import vtk\nfrom vtk.util import numpy_support\n"
                               "a = np.frombuffer(gzip.open('" + raw + "').read(), dtype='<i2')\n"
                               "img = vtk.vtkImageData(); img.SetDimensions(256, 256, 108); img.SetSpacing(0.9570312, 0.9570312, 1.5)\n"
                               "img.GetPointData().SetScalars(numpy_support.numpy_to_vtk(a, deep=1))\n"
                               "best = 1e9\n"
                               "for i in range(3):\n"
                               "    fe = vtk.vtkFlyingEdges3D(); fe.SetInputData(img); fe.SetValue(0, 226)\n"
                               "    t = time.perf_counter(); fe.Update(); best = min(best, time.perf_counter() - t)\n"
                               "print('%.3f %d' % (best, fe.GetOutput().GetNumberOfCells()))\n"
                               "PY";
        FILE* pipe = popen(py.c_str(), "r");
        double fe_s = -1;
        long fe_tris = 0;
        if (pipe) {
            if (std::fscanf(pipe, "%lf %ld", &fe_s, &fe_tris) != 2) fe_s = -1;
            pclose(pipe);
        }
        const double peers = (fe_s > 0 ? fe_s : 1.0) + 1.1;
        std::printf("    peers: VTK flying edges %s (%ld triangles) + CloudCompare C2M vertices only 1.10 s (issue figure) = %.2f s\n",
                    fe_s > 0 ? (std::to_string(fe_s).substr(0, 5) + " s measured").c_str() : "1.0 s (issue figure; /usr/bin/python3 has no vtk: apt-get install python3-vtk9)",
                    fe_tris, peers);
        const double ours = measure;
        std::printf("    voxray iso-surface + both directions: %.2f s -> %.2fx the peers' time (%.2fx faster); with loading %.2f s\n",
                    ours, ours / peers, peers / ours, ours + load);
        for (Triangle& t : mf.mesh.triangles) std::swap(t.y, t.z);  // the y mirror above turned the winding round
        bench_registration("InVesalius cranium, bone STL vs CT", volume, mf.mesh, o);
    } else {
        std::printf("real pair: skipped (%s not found)\n", ct.c_str());
    }
    fs::remove_all(tmp);
    return 0;
}
