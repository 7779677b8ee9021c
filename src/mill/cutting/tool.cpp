#include "voxray/mill/cutting/tool.h"

#include <sstream>

namespace voxray::mill {

namespace {
// sqrt(x^2 + y^2) without std::hypot's care for overflow, which costs more than the rest of a
// profile evaluation; tool coordinates are millimetres, far from overflow.
inline double norm2(double x, double y) { return std::sqrt(x * x + y * y); }
}  // namespace

const char* tool_type_name(ToolType type) {
    switch (type) {
        case ToolType::flat: return "flat";
        case ToolType::ball: return "ball";
        case ToolType::bull: return "bull";
    }
    return "?";
}

ProfileDistance profile_distance(const Profile& pr, double rho, double h) {
    const double r = pr.corner_radius;
    const Vec2d c(pr.radius - r, pr.h0 + r);
    if (r > 0.0 && rho > c.x && h < c.y) {
        const Vec2d v(rho - c.x, h - c.y);
        const double len = glm::length(v);
        // len == 0 only at the arc centre, possible only on a ball's axis where rho = 0 = c.x is
        // excluded by rho > c.x; kept for safety.
        return {len - r, len > 0.0 ? v / len : Vec2d(1.0, 0.0)};
    }
    const double dx = rho - pr.radius;
    const bool below = pr.h0 - h > h - pr.h1;  // nearer the bottom than the top
    const double dy = below ? pr.h0 - h : h - pr.h1;
    const double dydh = below ? -1.0 : 1.0;
    if (dx > 0.0 || dy > 0.0) {
        const Vec2d q(std::max(dx, 0.0), std::max(dy, 0.0));
        const double len = glm::length(q);
        return {len, Vec2d(q.x / len, dydh * q.y / len)};
    }
    return dx > dy ? ProfileDistance{dx, Vec2d(1.0, 0.0)} : ProfileDistance{dy, Vec2d(0.0, dydh)};
}

double profile_sdf(const Profile& pr, double rho, double h) {
    const double r = pr.corner_radius;
    const double cx = pr.radius - r, cy = pr.h0 + r;
    if (r > 0.0 && rho > cx && h < cy) return norm2(rho - cx, h - cy) - r;
    const double dx = rho - pr.radius;
    const double dy = std::max(pr.h0 - h, h - pr.h1);
    return norm2(std::max(dx, 0.0), std::max(dy, 0.0)) + std::min(std::max(dx, dy), 0.0);
}

double Tool::max_radius() const {
    return std::max({radius(), 0.5 * shank_diameter, has_holder() ? 0.5 * holder_diameter : 0.0});
}

namespace {

Tool make(ToolType type, double diameter, double corner_radius, double flute_length) {
    Tool t;
    t.type = type;
    t.diameter = diameter;
    t.corner_radius = corner_radius;
    t.flute_length = flute_length;
    t.shank_diameter = diameter;
    t.shank_length = flute_length;
    std::ostringstream name;
    name << diameter << " mm " << tool_type_name(type);
    t.name = name.str();
    validate_tool(t);
    return t;
}

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

Tool flat_end_mill(double diameter, double flute_length) { return make(ToolType::flat, diameter, 0.0, flute_length); }
Tool ball_end_mill(double diameter, double flute_length) {
    return make(ToolType::ball, diameter, 0.5 * diameter, flute_length);
}
Tool bull_nose_mill(double diameter, double corner_radius, double flute_length) {
    return make(ToolType::bull, diameter, corner_radius, flute_length);
}

void validate_tool(const Tool& t) {
    const std::string who = "tool " + std::to_string(t.number) + (t.name.empty() ? "" : " (" + t.name + ")");
    auto fail = [&](const std::string& what) { throw Error(t.loc, who + ": " + what); };
    auto positive = [&](const char* key, double v) {
        if (!(v > 0.0) || !std::isfinite(v)) fail(std::string(key) + " must be positive, got " + num(v));
    };
    positive("diameter", t.diameter);
    positive("flute_length", t.flute_length);
    positive("shank_diameter", t.shank_diameter);
    positive("shank_length", t.shank_length);
    const double R = t.radius();
    switch (t.type) {
        case ToolType::flat:
            if (t.corner_radius != 0.0) fail("a flat end mill has corner_radius 0, got " + num(t.corner_radius));
            break;
        case ToolType::ball:
            if (std::abs(t.corner_radius - R) > 1e-9 * R)
                fail("a ball end mill has corner_radius = diameter/2 = " + num(R) + ", got " + num(t.corner_radius));
            break;
        case ToolType::bull:
            if (!(t.corner_radius > 0.0 && t.corner_radius < R))
                fail("corner_radius must be in (0, diameter/2) = (0, " + num(R) + ") for a bull-nose mill, got " +
                     num(t.corner_radius));
            break;
    }
    if (t.flute_length < t.corner_radius)
        fail("flute_length " + num(t.flute_length) + " is shorter than the corner radius " + num(t.corner_radius));
    const bool holder_d = t.holder_diameter != 0.0, holder_l = t.holder_length != 0.0;
    if (holder_d != holder_l) fail("holder_diameter and holder_length must be given together");
    if (holder_d) {
        positive("holder_diameter", t.holder_diameter);
        positive("holder_length", t.holder_length);
    }
}

namespace {
double rho_of(const Vec3d& p) { return norm2(p.x, p.y); }
}  // namespace

double cutter_sdf(const Tool& tool, const Vec3d& p) { return profile_sdf(tool.cutter(), rho_of(p), p.z); }
double shank_sdf(const Tool& tool, const Vec3d& p) { return profile_sdf(tool.shank(), rho_of(p), p.z); }
double holder_sdf(const Tool& tool, const Vec3d& p) {
    if (!tool.has_holder()) return std::numeric_limits<double>::infinity();
    return profile_sdf(tool.holder(), rho_of(p), p.z);
}

}  // namespace voxray::mill
