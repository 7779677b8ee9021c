// The one-command look from files as users have them (issue 16): the same two-material part
// as a DICOM series, an OpenVDB fog volume and an STL mesh, each read from disk through the
// automatic scene and rendered; asserted on the image -- the air transparent (the corners see
// the black background), the part opaque and lit (the centre).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../io/dicom_test_util.h"
#include "auto_look_util.h"
#include "voxray/analysis/isosurface.h"
#include "voxray/integrator/render.h"
#include "voxray/mesh/write_mesh.h"
#include "voxray/scene/auto_scene.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/io/write_vdb.h"

namespace voxray {
namespace {

// A ball of radius 10 mm, value 1000 inside and 0 outside with a 0.5 mm partial-volume edge,
// on a 48^3 grid of 0.6 mm voxels (i16, as a CT's stored values).
Volume part_volume() {
    GridGeometry g;
    g.dims = Vec3i(48);
    g.spacing = Vec3d(0.6);
    g.origin = Vec3d(-14.1);
    Volume v(g, VoxelType::i16);
    for (int k = 0; k < 48; ++k)
        for (int j = 0; j < 48; ++j)
            for (int i = 0; i < 48; ++i) {
                const double r = glm::length(g.world_from_index(Vec3d(i, j, k)));
                v.set_value(i, j, k, std::round(1000.0 * (1.0 - 0.5 * (1.0 + std::tanh((r - 10.0) / 0.5)))));
            }
    v.update_range();
    return v;
}

Film render_file(const std::string& path) {
    const InputKind kind = input_kind(path);
    EXPECT_NE(kind, InputKind::scene) << path;
    VolumeReadOptions ro;
    ro.quiet = true;
    const std::string text = kind == InputKind::volume ? auto_volume_scene(path, read_volume(path, ro)) : auto_mesh_scene(path);
    return test::render_48(parse_scene(text, "<automatic scene for " + path + ">", {"film.width=48", "film.height=48"}), {}, ro);
}

TEST(AutoSceneFormats, DicomFolderVdbAndStlShowThePart) {
    const test::TempDir tmp;
    const Volume part = part_volume();
    // DICOM: one file per slice, stored values with slope 1, intercept 0.
    const std::string dicom = (tmp.path() / "ct").string();
    std::filesystem::create_directories(dicom);
    test::write_dicom_series(part, dicom, [](int k) { return "IM" + std::to_string(k); });
    test::expect_air_clear_and_core_opaque(render_file(dicom), "DICOM folder");
    // OpenVDB: a fog volume of the same values (f32).
    Volume f32(part.geometry(), VoxelType::f32);
    for (int k = 0; k < 48; ++k)
        for (int j = 0; j < 48; ++j)
            for (int i = 0; i < 48; ++i) f32.set_value(i, j, k, part.value(i, j, k));
    f32.update_range();
    write_vdb(f32, (tmp.path() / "part.vdb").string());
    test::expect_air_clear_and_core_opaque(render_file((tmp.path() / "part.vdb").string()), "OpenVDB");
    // STL: the part's iso-surface as a mesh.
    IsosurfaceOptions io;
    io.iso = 500.f;
    io.quiet = true;
    write_mesh(extract_isosurface(part, io), (tmp.path() / "part.stl").string());
    test::expect_air_clear_and_core_opaque(render_file((tmp.path() / "part.stl").string()), "STL");
}

}  // namespace
}  // namespace voxray
