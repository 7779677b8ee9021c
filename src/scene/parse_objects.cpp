// [[volume.object]] -> ObjectDesc, `labels` -> VolumeDesc::labels (see parse_objects.h).
#include "parse_objects.h"

#include "parse_surfaces.h"
#include "voxray/classify/parse_classifiers.h"
#include "voxray/scene/parse_colour.h"

namespace voxray {

// Declared with the objects (classify/object_map.h); defined here, with the scene keys they
// name, so that the scene parser links without the renderer (tests/fuzz).
const std::vector<std::string>& local_mode_names() {
    static const std::vector<std::string> names = {"dvr", "mip", "isosurface", "xray", "contour"};
    return names;
}

LocalMode parse_local_mode(const std::string& name) {
    if (name == "mip") return LocalMode::mip;
    if (name == "isosurface") return LocalMode::isosurface;
    if (name == "xray") return LocalMode::xray;
    if (name == "contour") return LocalMode::contour;
    return LocalMode::dvr;
}

}  // namespace voxray

namespace voxray::scene {

namespace {

std::pair<float, float> parse_pair(TableReader& r, const char* key, bool strictly_increasing) {
    const std::vector<double> v = *r.numbers(key, 2, 2);
    if (strictly_increasing ? !(v[1] > v[0]) : !(v[1] >= v[0]))
        r.fail(key, std::string("must be [lo, hi] with hi ") + (strictly_increasing ? ">" : ">=") + " lo, got [" +
                        std::to_string(v[0]) + ", " + std::to_string(v[1]) + "]");
    return {float(v[0]), float(v[1])};
}

ModulationDesc parse_modulation(const toml::table& t, const std::string& file) {
    TableReader r(t, file, "[volume.object].modulate", {"by", "object", "range", "invert"});
    ModulationDesc m;
    m.loc = r.loc();
    auto by = r.choice("by", {"value", "gradient", "distance"});
    if (!by) r.fail("by", "is required: \"value\", \"gradient\" or \"distance\"");
    m.by = *by == "value" ? ModulateBy::value : *by == "gradient" ? ModulateBy::gradient : ModulateBy::distance;
    if (auto o = r.string("object")) m.object = *o;
    if (m.by == ModulateBy::distance && m.object.empty())
        r.fail("object", "is required with by = \"distance\": the name of the object to measure the distance to");
    if (m.by != ModulateBy::distance && r.has("object")) r.fail("object", "applies only to by = \"distance\"");
    if (!r.has("range")) r.fail("range", "is required: [lo, hi] over which the modulation ramps");
    std::tie(m.lo, m.hi) = parse_pair(r, "range", true);
    if (auto v = r.boolean("invert")) m.invert = *v;
    r.finish();
    return m;
}

ObjectClip parse_object_clip(const toml::node& n, const std::string& file, int i) {
    const toml::table* t = n.as_table();
    if (!t) throw Error(loc_of(n, file), "object clip plane " + std::to_string(i) + ": expected a table {point, normal, mode}");
    TableReader c(*t, file, "object clip plane " + std::to_string(i), {"point", "normal", "mode"});
    ObjectClip clip;
    if (auto pt = c.vec3("point")) clip.point = Vec3f(*pt);
    auto normal = c.vec3("normal");
    if (!normal) c.fail("normal", "is required: the direction of the side that is cut away");
    if (glm::length(*normal) == 0.0) c.fail("normal", "must not be the zero vector");
    clip.normal = Vec3f(glm::normalize(*normal));
    if (auto m = c.choice("mode", local_mode_names())) clip.mode = parse_local_mode(*m);
    c.finish();
    return clip;
}

ObjectDesc parse_object(TableReader r, int index) {
    ObjectDesc o;
    o.loc = r.loc();
    o.name = r.string("name").value_or("object" + std::to_string(index));
    if (auto l = r.integer("label", 0, 65535)) o.label = int(*l);
    if (r.has("range")) o.range = parse_pair(r, "range", false);
    if (o.label && o.range) r.fail("range", "give label (with a label volume) or range (threshold segmentation), not both");
    if (!o.label && !o.range) r.fail("label", "an object needs label = N (with labels = \"file\") or range = [lo, hi]");
    if (auto m = r.choice("mode", local_mode_names())) o.mode = parse_local_mode(*m);
    if (auto a = r.number("opacity", 0.0, 1.0)) o.opacity = float(*a);
    if (const toml::table* t = r.subtable("transfer")) o.classifier = parse_opacity_classifier(*t, r.file());
    if (const toml::table* t = r.subtable("material")) o.material = parse_material_classifier(*t, r.file());
    if (auto c = parse_colour(r, "color", ColourRole::reflectance)) {
        o.color = c->rgb;
        o.color_spectrum = c->spectrum;
    }
    if (auto v = r.number("iso")) o.iso = float(*v);
    if (r.has("window")) o.window = parse_pair(r, "window", true);
    if (auto v = r.number("sharpness", 0.0, 1e3)) o.sharpness = float(*v);
    if (const toml::table* t = r.subtable("modulate")) o.modulate = parse_modulation(*t, r.file());
    if (const toml::array* planes = r.array("clip")) {
        int i = 0;
        for (const toml::node& n : *planes) o.clips.push_back(parse_object_clip(n, r.file(), ++i));
    }
    r.finish();
    return o;
}

}  // namespace

const std::vector<std::string>& object_volume_keys() {
    static const std::vector<std::string> keys = {"labels", "object"};
    return keys;
}

void parse_objects(TableReader& r, const std::string& scene_dir, VolumeDesc& volume) {
    if (auto l = r.string("labels")) volume.labels = resolve_scene_path(scene_dir, *l);
    const toml::array* objects = r.array("object");
    if (!objects) {
        if (!volume.labels.empty()) r.fail("labels", "a label volume needs [[volume.object]] tables that pick its labels");
        return;
    }
    int i = 0;
    for (const toml::node& n : *objects) {
        const toml::table* t = n.as_table();
        if (!t) throw Error(loc_of(n, r.file()), "object: expected [[volume.object]] tables");
        ++i;
        volume.objects.push_back(parse_object(TableReader(*t, r.file(), "[[volume.object]] #" + std::to_string(i),
                                                          {"name", "label", "range", "mode", "opacity", "transfer", "material", "color",
                                                           "iso", "window", "sharpness", "modulate", "clip"}),
                                              i));
        for (int q = 0; q + 1 < i; ++q)
            if (volume.objects[size_t(q)].name == volume.objects.back().name)
                throw Error(volume.objects.back().loc, "object name '" + volume.objects.back().name + "' is used twice");
    }
    // Whether objects are picked by label or by range is checked when the volume is built
    // (build_object_set): programs may give the label volume in memory.
}

}  // namespace voxray::scene
