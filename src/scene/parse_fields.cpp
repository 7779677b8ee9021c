// [[field]] tables and the names they are referred to by: see parse_fields.h.
#include "parse_fields.h"

#include <map>

#include "parse_volume_source.h"
#include "voxray/volume/parse_sampling.h"

namespace voxray::scene {

const std::vector<std::string>& field_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k = {"name", "derive", "from", "sigma", "radius", "label", "range", "outside"};
        for (const std::string& s : volume_source_keys()) k.push_back(s);
        return k;
    }();
    return keys;
}

FieldDesc parse_field(TableReader r, const std::string& scene_path, int index) {
    FieldDesc f;
    f.loc = r.loc();
    auto name = r.string("name");
    if (!name || name->empty()) r.fail("name", "is required: classifiers refer to the field by it (field = \"...\")");
    f.name = *name;
    f.source.name = f.name;
    f.source.loc = f.loc;
    (void)index;
    if (auto op = r.choice("derive", derive_op_names())) {
        DeriveOp d{};
        parse_derive_op(*op, d);
        f.derive = d;
        for (const char* k : {"file", "phantom", "voxelize", "raw", "translate", "filters"})
            if (r.has(k)) r.fail(k, "a derived field lives on the grid of the field it is derived from; give either derive or a source");
        auto from = r.string("from");
        if (!from) r.fail("derive", "needs from = \"name\": the [[volume]] or [[field]] it is derived from");
        f.from = *from;
        f.from_loc = r.loc("from");
        if (d == DeriveOp::gaussian) {
            if (auto s = r.number("sigma", 0.1, 16.0)) f.params.sigma = *s;
        } else if (r.has("sigma")) {
            r.fail("sigma", "belongs to derive = \"gaussian\"");
        }
        if (d == DeriveOp::median) {
            if (auto n = r.integer("radius", 1, 2)) f.params.radius = int(*n);
        } else if (r.has("radius")) {
            r.fail("radius", "belongs to derive = \"median\"");
        }
        if (d == DeriveOp::distance) {
            if (r.has("label") == r.has("range"))
                r.fail(r.has("label") ? "range" : "derive",
                       "derive = \"distance\" needs one of label = N (distance to that label) or range = [lo, hi] (to the "
                       "voxels with values in it)");
            if (auto l = r.number("label")) f.params.lo = f.params.hi = *l;
            if (auto range = r.numbers("range", 2, 2)) {
                if (!((*range)[0] <= (*range)[1])) r.fail("range", "must be [lo, hi] with lo <= hi");
                f.params.lo = (*range)[0];
                f.params.hi = (*range)[1];
            }
        } else {
            for (const char* k : {"label", "range"})
                if (r.has(k)) r.fail(k, "belongs to derive = \"distance\"");
        }
        // How the derived field is sampled (reconstruction, gradient) is still the classifier's choice.
        f.source.sampling = parse_sampling_desc(r);
    } else {
        for (const char* k : {"from", "sigma", "radius", "label", "range"})
            if (r.has(k)) r.fail(k, "belongs to a derived field (derive = \"...\")");
        parse_volume_source(r, scene_path, f.source, "field");
    }
    if (auto o = r.number("outside")) f.outside = *o;
    r.finish();
    return f;
}

void check_field_names(const SceneDesc& scene) {
    std::map<std::string, SourceLoc> names;
    std::vector<std::string> known;
    auto add = [&](const std::string& name, const SourceLoc& loc, const char* what) {
        if (auto it = names.find(name); it != names.end())
            throw Error(loc, std::string(what) + " name '" + name + "' is already used at " + it->second.str());
        names[name] = loc;
        known.push_back(name);
    };
    for (const VolumeDesc& v : scene.volumes) add(v.name, v.loc, "[[volume]]");
    for (const FieldDesc& f : scene.fields) add(f.name, f.loc, "[[field]]");
    auto check = [&](const std::string& name, const SourceLoc& loc, const char* key) {
        if (name.empty() || names.count(name)) return;
        const std::string hint = did_you_mean(name, known);
        throw Error(loc, std::string(key) + " = \"" + name + "\": no [[field]] or [[volume]] has this name" +
                             (hint.empty() ? "" : "; " + hint));
    };
    for (const VolumeDesc& v : scene.volumes) {
        check(v.opacity_field, v.opacity_field_loc, "field");
        check(v.material_field, v.material_field_loc, "field");
    }
    std::map<std::string, const FieldDesc*> by_name;
    for (const FieldDesc& f : scene.fields) {
        if (f.derive) check(f.from, f.from_loc, "from");
        by_name[f.name] = &f;
    }
    // A chain of `from`s must end at a loaded field or a volume.
    for (const FieldDesc& f : scene.fields) {
        const FieldDesc* at = &f;
        for (size_t hops = 0; at && at->derive; ++hops) {
            if (hops > scene.fields.size())
                throw Error(f.from_loc, "field '" + f.name + "' is derived from itself (a cycle of from = ...)");
            auto it = by_name.find(at->from);
            at = it == by_name.end() ? nullptr : it->second;
        }
    }
}

}  // namespace voxray::scene
