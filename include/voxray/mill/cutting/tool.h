// Milling cutters for 3-axis simulation: flat, ball and bull-nose end mills with their shank
// and an optional holder, and the exact signed distance to each part.
//
// Frame: the tool axis is +z and the control point (where G-code puts the tool) is the centre
// of the tip. A point p_from_tip = x - tip is written in meridian coordinates
//     rho = sqrt(p.x^2 + p.y^2)   (distance from the axis),   h = p.z   (height above the tip).
// Every part is a solid of revolution of a 2-D profile in the (rho, h) half-plane:
//     cutter  rho <= R = D/2,  0 <= h <= flute_length, bottom outer corner rounded with radius r
//             (r = 0 flat, 0 < r < R bull-nose, r = R ball)
//     shank   rho <= shank_diameter/2,  flute_length <= h <= flute_length + shank_length
//     holder  rho <= holder_diameter/2, above the shank, holder_length tall (optional)
// Each profile is convex, so the revolved solid is convex and its signed distance (negative
// inside) is the 2-D signed distance of the profile at (rho, h) -- see profile_sdf.
#pragma once

#include <string>

#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray::mill {

using Vec2d = glm::dvec2;

enum class ToolType { flat, ball, bull };
const char* tool_type_name(ToolType type);  // "flat", "ball", "bull"

// The meridian profile of one convex tool part: the rectangle rho in [0, radius],
// h in [h0, h1] whose bottom outer corner (radius, h0) is rounded with corner_radius.
// Requires 0 <= corner_radius <= radius and corner_radius <= h1 - h0.
struct Profile {
    double radius = 0.0;
    double h0 = 0.0, h1 = 0.0;
    double corner_radius = 0.0;
};

// A profile's signed distance and its gradient (d/drho, d/dh), for minimisers.
struct ProfileDistance {
    double value = 0.0;
    Vec2d gradient{0.0};
};

// Exact signed distance to the revolved profile at meridian coordinates (rho >= 0, h).
// With c = (radius - r, h0 + r) the centre of the corner arc:
//     corner zone (rho > c.rho and h < c.h):  |(rho, h) - c| - r
//     elsewhere: the box [-radius, radius] x [h0, h1]:  with dx = rho - radius,
//                dy = max(h0 - h, h - h1):  |max((dx, dy), 0)| + min(max(dx, dy), 0)
// The corner formula is exact in its zone because the arc is the nearest boundary there; outside
// the zone the arc's tangent lines at its ends (the bottom and the side) are the nearest
// supporting lines, so the box formula is exact both outside and inside. It is nondecreasing in
// rho at fixed h (what the closed form for horizontal moves relies on).
double profile_sdf(const Profile& profile, double rho, double h);
ProfileDistance profile_distance(const Profile& profile, double rho, double h);

struct Tool {
    int number = 0;           // T word
    std::string name;
    ToolType type = ToolType::flat;
    double diameter = 0.0;         // D, mm
    double corner_radius = 0.0;    // 0 flat, D/2 ball, in (0, D/2) bull
    double flute_length = 0.0;     // height of the cutting part above the tip
    double shank_diameter = 0.0;
    double shank_length = 0.0;
    double holder_diameter = 0.0;  // 0 = no holder
    double holder_length = 0.0;
    SourceLoc loc;                 // where the tool was defined, for later messages

    double radius() const { return 0.5 * diameter; }
    bool has_holder() const { return holder_length > 0.0 && holder_diameter > 0.0; }
    double length() const { return flute_length + shank_length + (has_holder() ? holder_length : 0.0); }
    // The largest radius of any part: what a sweep can reach sideways.
    double max_radius() const;

    Profile cutter() const { return {radius(), 0.0, flute_length, corner_radius}; }
    Profile shank() const { return {0.5 * shank_diameter, flute_length, flute_length + shank_length, 0.0}; }
    Profile holder() const {
        return {0.5 * holder_diameter, flute_length + shank_length, flute_length + shank_length + holder_length, 0.0};
    }
};

// Tools with a shank as wide as the cutter and as long as the flutes, no holder; validated.
Tool flat_end_mill(double diameter, double flute_length);
Tool ball_end_mill(double diameter, double flute_length);
Tool bull_nose_mill(double diameter, double corner_radius, double flute_length);

// Throws voxray::Error (at tool.loc) naming the first rule broken: sizes must be positive and
// finite, the corner radius must fit the type (0 flat, D/2 ball, 0 < r < D/2 bull), the flutes
// must be at least as long as the corner radius, holder diameter and length come together.
void validate_tool(const Tool& tool);

// Signed distances (mm, negative inside) at a point given relative to the tip.
double cutter_sdf(const Tool& tool, const Vec3d& p_from_tip);
double shank_sdf(const Tool& tool, const Vec3d& p_from_tip);
double holder_sdf(const Tool& tool, const Vec3d& p_from_tip);  // +infinity without a holder

}  // namespace voxray::mill
