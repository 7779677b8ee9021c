// [volume.opacity] and [volume.material] -> classifiers. One parse function per method.
#include "voxray/classify/parse_classifiers.h"

#include "voxray/scene/parse_colour.h"
#include "voxray/scene/toml_reader.h"

namespace voxray {

using scene::TableReader;
using scene::parse_colour;
using scene::ColourRole;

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

// Calls f(table, where) for every element of the array of tables `key` (required).
template <class F>
void each_table(TableReader& r, const char* key, const std::string& what, const char* example, F&& f) {
    const toml::array* arr = r.array(key);
    if (!arr) r.fail(key, std::string("is required: e.g. ") + example);
    if (arr->empty()) r.fail(key, std::string("must not be empty: e.g. ") + example);
    int i = 0;
    for (const toml::node& n : *arr) {
        const std::string where = what + " " + std::to_string(++i);
        const toml::table* t = n.as_table();
        if (!t) throw Error(scene::loc_of(n, r.file()), where + ": expected a table {...}");
        f(*t, where);
    }
}

// Classifier constructors throw plain Errors; give them the table's location.
template <class Make>
auto located(const TableReader& r, const char* key, Make&& make) {
    try {
        return make();
    } catch (const Error& e) {
        if (!e.loc().file.empty()) throw;
        throw Error(r.loc(key), e.what());
    }
}

LinearOpacity parse_linear_opacity(TableReader& r) {
    return LinearOpacity(parse_points<OpacityPoint>(
        r, "opacity", {"value", "alpha", "p"}, "points = [{value = 0, alpha = 0}, {value = 255, alpha = 1}]",
        [](TableReader& p, OpacityPoint& pt) {
            pt.alpha = float(p.number("alpha", 0.0, 1.0).value_or(0.0));
            pt.p = float(p.number("p", 0.0, 1.0).value_or(0.0));
        }));
}

LevoyIsovalueClassifier parse_levoy_isovalue(TableReader& r) {
    std::vector<Isovalue> isos;
    each_table(r, "isovalues", "isovalue", "isovalues = [{value = 128, alpha = 1, thickness = 2}]",
               [&](const toml::table& t, const std::string& where) {
                   TableReader p(t, r.file(), where, {"value", "alpha", "thickness"});
                   Isovalue iso;
                   auto value = p.number("value");
                   if (!value) p.fail("value", "is required");
                   iso.value = float(*value);
                   iso.alpha = float(p.number("alpha", 0.0, 1.0).value_or(1.0));
                   iso.thickness = float(p.number("thickness", 1e-3, 1e4).value_or(1.0));
                   p.finish();
                   isos.push_back(iso);
               });
    r.finish();
    return located(r, "isovalues", [&] { return LevoyIsovalueClassifier(std::move(isos)); });
}

LevoyBoundaryClassifier parse_levoy_boundary(TableReader& r) {
    const float h = float(r.number("h", 1e-6, 1e6).value_or(1.0));
    auto points = parse_points<BoundaryPoint>(
        r, "boundary", {"value", "alpha"}, "points = [{value = 50, alpha = 0}, {value = 200, alpha = 1}]",
        [](TableReader& p, BoundaryPoint& pt) { pt.alpha = float(p.number("alpha", 0.0, 1.0).value_or(0.0)); });
    return located(r, "points", [&] { return LevoyBoundaryClassifier(std::move(points), h); });
}

TransferFunction1D parse_tf1d(TableReader& r) {
    const auto outside = r.choice("outside", {"zero", "clamp"}).value_or("zero");
    std::vector<TfPoint> points;
    each_table(r, "points", "tf1d point", "points = [{value = 0, alpha = 0}, {value = 255, alpha = 1}]",
               [&](const toml::table& t, const std::string& where) {
                   TableReader p(t, r.file(), where, {"value", "alpha"});
                   TfPoint pt;
                   auto value = p.number("value");
                   if (!value) p.fail("value", "is required");
                   pt.value = float(*value);
                   pt.alpha = float(p.number("alpha", 0.0, 1.0).value_or(0.0));
                   p.finish();
                   if (!points.empty() && pt.value < points.back().value)
                       p.fail("value", "values must not decrease from one point to the next");
                   points.push_back(pt);
               });
    r.finish();
    const auto mode = outside == "clamp" ? TransferFunction1D::Outside::clamp : TransferFunction1D::Outside::zero;
    return located(r, "points", [&] { return TransferFunction1D(std::move(points), mode); });
}

Tf2dWidget parse_widget(const toml::table& t, const std::string& file, const std::string& where) {
    const auto shape = TableReader(t, file, where, {}).choice("shape", {"box", "triangle"}).value_or("box");
    const bool box = shape == "box";
    TableReader p(t, file, where + " (" + shape + ")",
                  box ? std::vector<std::string>{"shape", "value", "gradient", "alpha", "soft"}
                      : std::vector<std::string>{"shape", "value", "half_width", "gradient", "alpha", "soft"});
    Tf2dWidget w;
    w.shape = box ? Tf2dWidget::Shape::box : Tf2dWidget::Shape::triangle;
    if (box) {
        auto v = p.numbers("value", 2, 2);
        if (!v) p.fail("value", "is required: the value range [lo, hi]");
        if (!((*v)[0] <= (*v)[1])) p.fail("value", "needs lo <= hi");
        w.value_lo = float((*v)[0]);
        w.value_hi = float((*v)[1]);
    } else {
        auto v = p.number("value");
        if (!v) p.fail("value", "is required: the apex value");
        w.value = float(*v);
        auto hw = p.number("half_width", 0.0);
        if (!hw) p.fail("half_width", "is required: the half-width in value at gradient 1");
        w.half_width = float(*hw);
    }
    if (auto g = p.numbers("gradient", 2, 2)) {
        if (!((*g)[0] >= 0.0 && (*g)[0] <= (*g)[1] && (*g)[1] <= 1.0))
            p.fail("gradient", "must be [lo, hi] with 0 <= lo <= hi <= 1");
        w.g_lo = float((*g)[0]);
        w.g_hi = float((*g)[1]);
    }
    w.alpha = float(p.number("alpha", 0.0, 1.0).value_or(1.0));
    w.soft = float(p.number("soft", 0.0, 1.0).value_or(0.0));
    p.finish();
    return w;
}

TransferFunction2D parse_tf2d(TableReader& r) {
    std::vector<Tf2dWidget> widgets;
    each_table(r, "widgets", "tf2d widget", "widgets = [{shape = \"box\", value = [100, 200], gradient = [0.2, 1]}]",
               [&](const toml::table& t, const std::string& where) { widgets.push_back(parse_widget(t, r.file(), where)); });
    r.finish();
    return located(r, "widgets", [&] { return TransferFunction2D(std::move(widgets)); });
}

LinearMaterial parse_linear_material(TableReader& r) {
    return LinearMaterial(parse_points<MaterialPoint>(
        r, "material", {"value", "color", "ambient", "diffuse", "specular", "shininess", "p"},
        "points = [{value = 0, color = [1, 1, 1]}, {value = 255, color = [1, 0.9, 0.8]}]",
        [](TableReader& p, MaterialPoint& pt) {
            Material& m = pt.material;
            m.color = Vec3f(1.f);
            if (auto c = parse_colour(p, "color", ColourRole::reflectance)) {
                m.color = c->rgb;
                pt.spectrum = c->spectrum;
            }
            m.ambient = float(p.number("ambient", 0.0, 1e3).value_or(0.2));
            m.diffuse = float(p.number("diffuse", 0.0, 1e3).value_or(0.7));
            m.specular = float(p.number("specular", 0.0, 1e3).value_or(0.3));
            m.shininess = float(p.number("shininess", 0.0, 1e4).value_or(20.0));
            pt.p = float(p.number("p", 0.0, 1.0).value_or(0.0));
        }));
}

}  // namespace

namespace {
// The method's keys plus `field` when the caller takes one; reads it.
TableReader classifier_reader(const toml::table& table, const std::string& file, const char* where,
                              std::vector<std::string> keys, ClassifierField* field) {
    if (field) keys.push_back("field");
    TableReader r(table, file, where, std::move(keys));
    if (field)
        if (auto name = r.string("field")) {
            if (name->empty()) r.fail("field", "must name a [[field]] (or the volume itself)");
            *field = ClassifierField{*name, r.loc("field")};
        }
    return r;
}
}  // namespace

OpacityClassifier parse_opacity_classifier(const toml::table& table, const std::string& file, ClassifierField* field) {
    // The method decides which keys the table may hold, so that a did-you-mean names keys of
    // the chosen classifier only.
    const char* where = "[volume.opacity]";
    const std::string method = TableReader(table, file, where, {})
                                   .choice("method", {"linear", "levoy-isovalue", "levoy-boundary", "tf1d", "tf2d"})
                                   .value_or("linear");
    if (method == "levoy-isovalue") {
        TableReader r = classifier_reader(table, file, where, {"method", "isovalues"}, field);
        return parse_levoy_isovalue(r);
    }
    if (method == "levoy-boundary") {
        TableReader r = classifier_reader(table, file, where, {"method", "points", "h"}, field);
        return parse_levoy_boundary(r);
    }
    if (method == "tf1d") {
        TableReader r = classifier_reader(table, file, where, {"method", "points", "outside"}, field);
        return parse_tf1d(r);
    }
    if (method == "tf2d") {
        TableReader r = classifier_reader(table, file, where, {"method", "widgets"}, field);
        return parse_tf2d(r);
    }
    TableReader r = classifier_reader(table, file, where, {"method", "points"}, field);
    return parse_linear_opacity(r);
}

LinearMaterial parse_material_classifier(const toml::table& table, const std::string& file, ClassifierField* field) {
    TableReader r = classifier_reader(table, file, "[volume.material]", {"method", "points"}, field);
    r.choice("method", {"linear"});
    return parse_linear_material(r);
}

}  // namespace voxray
