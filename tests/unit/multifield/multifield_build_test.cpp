// What build_scene makes of [[field]]s: only what a classifier reads, intermediates freed,
// fields kept by a cache across builds, and clear errors for what cannot be drawn.
#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/fields/derive_field.h"

using namespace voxray;

namespace {

const std::string kVolume = R"(
[film]
width = 8
height = 8
[[volume]]
name = "sphere"
phantom = { kind = "sphere", dims = 16, type = "u8" }
)";

const FieldStat* stat_of(const RenderScene& s, const std::string& name) {
    for (const FieldStat& f : s.stats.fields)
        if (f.name == name) return &f;
    return nullptr;
}

std::string error_of(const std::string& text) {
    try {
        build_scene(parse_scene(text, "scene.toml"));
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(MultifieldBuild, AFieldNoClassifierReadsIsNeverLoaded) {
    const std::string text = kVolume + "[[field]]\nname = \"later\"\nfile = \"/nonexistent/never-read.nrrd\"\n";
    const RenderScene scene = build_scene(parse_scene(text, "scene.toml"));
    EXPECT_TRUE(scene.fields.empty());
    EXPECT_TRUE(scene.stats.fields.empty());
    EXPECT_EQ(scene.stats.field_bytes, 0u);
    // Once a classifier reads it, it is loaded, and a failure names the file.
    const std::string used = kVolume + "[volume.material]\nfield = \"later\"\n[[field]]\nname = \"later\"\nfile = \"/nonexistent/never-read.nrrd\"\n";
    EXPECT_NE(error_of(used).find("never-read.nrrd"), std::string::npos) << error_of(used);
}

TEST(MultifieldBuild, IntermediatesAreFreedAndACacheKeepsFieldsAcrossBuilds) {
    const std::string fields = R"(
[[field]]
name = "smooth"
derive = "gaussian"
from = "sphere"
sigma = 1.5
[[field]]
name = "edge"
derive = "gradient_magnitude"
from = "smooth"
)";
    const std::string text = kVolume + "[volume.material]\nfield = \"edge\"\n" + fields;
    FieldCache cache;
    const RenderScene first = build_scene(parse_scene(text, "scene.toml"), VolumeReadOptions{}, &cache);
    ASSERT_EQ(first.fields.size(), 1u);
    EXPECT_EQ(first.volumes[0].material_field, 0);
    EXPECT_EQ(first.volumes[0].opacity_field, -1);
    ASSERT_NE(stat_of(first, "edge"), nullptr);
    ASSERT_NE(stat_of(first, "smooth"), nullptr);
    EXPECT_EQ(stat_of(first, "edge")->state, "computed");
    EXPECT_EQ(stat_of(first, "smooth")->state, "freed");
    EXPECT_EQ(stat_of(first, "edge")->bytes, 16u * 16u * 16u * 4u);
    EXPECT_EQ(first.stats.field_bytes, 16u * 16u * 16u * 4u);  // the intermediate is not held
    EXPECT_EQ(cache.entry_count(), 1u);
    // The field is |grad| of the Gaussian of the volume.
    DeriveParams g;
    g.sigma = 1.5;
    const Volume want = derive_field(derive_field(first.volumes[0].volume, DeriveOp::gaussian, g), DeriveOp::gradient_magnitude, {});
    for (size_t i = 0; i < want.voxel_count(); ++i) ASSERT_EQ(first.fields[0].volume->data<float>()[i], want.data<float>()[i]);

    // A rebuild with another step (as a sweep does) takes it from the cache, and does not
    // remake the intermediate.
    const RenderScene second = build_scene(parse_scene(text, "scene.toml", {"volume.step=0.25"}), VolumeReadOptions{}, &cache);
    EXPECT_EQ(stat_of(second, "edge")->state, "cached");
    EXPECT_EQ(stat_of(second, "smooth"), nullptr);
    EXPECT_EQ(second.fields[0].volume.get(), first.fields[0].volume.get());
    // Another sigma is another field.
    const RenderScene third = build_scene(parse_scene(text, "scene.toml", {"field.0.sigma=2"}), VolumeReadOptions{}, &cache);
    EXPECT_EQ(stat_of(third, "edge")->state, "computed");
    EXPECT_EQ(cache.entry_count(), 1u) << "the sigma 1.5 field is freed: nothing reads it now";
    // A build whose classifiers read no field frees everything.
    build_scene(parse_scene(kVolume + fields, "scene.toml"), VolumeReadOptions{}, &cache);
    EXPECT_EQ(cache.entry_count(), 0u);
    EXPECT_EQ(cache.size_bytes(), 0u);
}

TEST(MultifieldBuild, TheVolumesOwnNameReadsItsOwnValues) {
    const RenderScene scene = build_scene(parse_scene(kVolume + "[volume.opacity]\nfield = \"sphere\"\n", "scene.toml"));
    EXPECT_EQ(scene.volumes[0].opacity_field, -1);
    EXPECT_TRUE(scene.fields.empty());
}

TEST(MultifieldBuild, DefaultClassificationIsPlacedOnTheFieldsValues) {
    const std::string text = kVolume + R"([volume.opacity]
field = "far"
[[field]]
name = "far"
derive = "distance"
from = "sphere"
range = [128, 255]
)";
    const RenderScene scene = build_scene(parse_scene(text, "scene.toml"));
    ASSERT_EQ(scene.fields.size(), 1u);
    const Volume& far = *scene.fields[0].volume;
    EXPECT_EQ(far.min_value(), 0.0);
    EXPECT_GT(far.max_value(), 1.0);
    // The default opacity is transparent below 30 % of the field's range.
    EXPECT_EQ(scene.volumes[0].opacity(float(0.29 * far.max_value()), 0.f), 0.f);
    EXPECT_GT(scene.volumes[0].opacity(float(far.max_value()), 0.f), 0.5f);
}

TEST(MultifieldBuild, ModesThatCannotReadFieldsSaySo) {
    const std::string fields = "[[field]]\nname = \"heat\"\nphantom = { kind = \"sphere\", dims = 8 }\n";
    const std::string mip = "[render]\nmode = \"mip\"\n" + kVolume + "[volume.material]\nfield = \"heat\"\n" + fields;
    EXPECT_NE(error_of(mip).find("scene.toml:11:9: [volume.material] field: colour from another field is drawn by [render] mode"),
              std::string::npos)
        << error_of(mip);
    const std::string iso = "[render]\nmode = \"isosurface\"\n" + kVolume + "[volume.opacity]\nfield = \"heat\"\n" + fields;
    EXPECT_NE(error_of(iso).find("not \"isosurface\""), std::string::npos) << error_of(iso);
    // Two drawn volumes: the message says how to give the second one.
    const std::string two = kVolume + "[[volume]]\nname = \"b\"\nphantom = { kind = \"torus\", dims = 8 }\n";
    EXPECT_NE(error_of(two).find("[[field]]"), std::string::npos) << error_of(two);
}
