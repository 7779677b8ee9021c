// [volume.opacity] and [volume.material] -> classifiers. One parse function per method.
#include "voxray/classify/parse_classifiers.h"

#include "voxray/scene/toml_reader.h"

namespace voxray {

using scene::TableReader;

namespace {

// The control points of a classifier: an array of tables with strictly increasing `value`,
// each read by `read_point` (which fills everything but the value).
template <class Point, class ReadPoint>
std::vector<Point> parse_points(TableReader& r, const std::string& what, std::vector<std::string> keys,
                                const char* example, ReadPoint&& read_point) {
    const toml::array* pts = r.array("points");
    if (!pts) r.fail("points", std::string("is required: e.g. ") + example);
    std::vector<Point> points;
    int i = 0;
    for (const toml::node& n : *pts) {
        const std::string where = what + " point " + std::to_string(++i);
        const toml::table* t = n.as_table();
        if (!t) throw Error(scene::loc_of(n, r.file()), where + ": expected a table {value = .., ...}");
        TableReader p(*t, r.file(), where, keys);
        Point pt;
        auto value = p.number("value");
        if (!value) p.fail("value", "is required");
        pt.value = float(*value);
        read_point(p, pt);
        p.finish();
        if (!points.empty() && !(points.back().value < pt.value))
            p.fail("value", "values must increase from one point to the next");
        points.push_back(pt);
    }
    if (points.size() < 2) r.fail("points", "needs at least two points");
    r.finish();
    return points;
}

LinearOpacity parse_linear_opacity(TableReader& r) {
    return LinearOpacity(parse_points<OpacityPoint>(
        r, "opacity", {"value", "alpha", "p"}, "points = [{value = 0, alpha = 0}, {value = 255, alpha = 1}]",
        [](TableReader& p, OpacityPoint& pt) {
            pt.alpha = float(p.number("alpha", 0.0, 1.0).value_or(0.0));
            pt.p = float(p.number("p", 0.0, 1.0).value_or(0.0));
        }));
}

LinearMaterial parse_linear_material(TableReader& r) {
    return LinearMaterial(parse_points<MaterialPoint>(
        r, "material", {"value", "color", "ambient", "diffuse", "specular", "shininess", "p"},
        "points = [{value = 0, color = [1, 1, 1]}, {value = 255, color = [1, 0.9, 0.8]}]",
        [](TableReader& p, MaterialPoint& pt) {
            Material& m = pt.material;
            m.color = Vec3f(p.vec3("color", true).value_or(Vec3d(1.0)));
            if (glm::any(glm::lessThan(m.color, Vec3f(0.f)))) p.fail("color", "components must not be negative");
            m.ambient = float(p.number("ambient", 0.0, 1e3).value_or(0.2));
            m.diffuse = float(p.number("diffuse", 0.0, 1e3).value_or(0.7));
            m.specular = float(p.number("specular", 0.0, 1e3).value_or(0.3));
            m.shininess = float(p.number("shininess", 0.0, 1e4).value_or(20.0));
            pt.p = float(p.number("p", 0.0, 1.0).value_or(0.0));
        }));
}

}  // namespace

OpacityClassifier parse_opacity_classifier(const toml::table& table, const std::string& file) {
    TableReader r(table, file, "[volume.opacity]", {"method", "points"});
    r.choice("method", {"linear"});
    return parse_linear_opacity(r);
}

LinearMaterial parse_material_classifier(const toml::table& table, const std::string& file) {
    TableReader r(table, file, "[volume.material]", {"method", "points"});
    r.choice("method", {"linear"});
    return parse_linear_material(r);
}

}  // namespace voxray
