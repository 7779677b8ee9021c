// Tool shapes against truth that does not use the profile formula: the distance to a densely
// sampled boundary of the meridian profile, the sphere of a ball's tip, finite differences.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "voxray/mill/cutting/tool.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

// The closed boundary of the profile mirrored about the axis, as points 1e-4 mm apart, and
// whether (rho, h) is inside -- written from the shape's description, not from profile_sdf.
struct SampledProfile {
    std::vector<Vec2d> pts;
    Profile pr;
    explicit SampledProfile(const Profile& p) : pr(p) {
        const double step = 1e-4, R = p.radius, r = p.corner_radius;
        auto line = [&](Vec2d a, Vec2d b) {
            const int n = std::max(1, int(glm::length(b - a) / step));
            for (int i = 0; i <= n; ++i) pts.push_back(a + (b - a) * (double(i) / n));
        };
        for (double s : {-1.0, 1.0}) {
            line({s * (R - r), p.h0}, {0.0, p.h0});           // bottom
            line({s * R, p.h0 + r}, {s * R, p.h1});            // side
            line({s * R, p.h1}, {0.0, p.h1});                  // top
            const int n = std::max(1, int(0.5 * kPi * r / step));
            for (int i = 0; i <= n; ++i) {                     // corner arc
                const double a = 0.5 * kPi * i / n;
                pts.push_back({s * (R - r + r * std::cos(a)), p.h0 + r - r * std::sin(a)});
            }
        }
    }
    bool inside(double rho, double h) const {
        const double R = pr.radius, r = pr.corner_radius;
        if (rho > R || h < pr.h0 || h > pr.h1) return false;
        if (rho > R - r && h < pr.h0 + r) return glm::length(Vec2d(rho - (R - r), h - (pr.h0 + r))) <= r;
        return true;
    }
    double sdf(double rho, double h) const {
        double d = 1e300;
        for (const Vec2d& q : pts) d = std::min(d, glm::length(q - Vec2d(rho, h)));
        return inside(rho, h) ? -d : d;
    }
};

}  // namespace

TEST(MillTool, ProfileDistanceMatchesSampledBoundary) {
    const Tool tools[] = {flat_end_mill(6, 10), ball_end_mill(6, 10), bull_nose_mill(8, 1.5, 12)};
    std::mt19937 rng(8);
    for (const Tool& t : tools) {
        const SampledProfile sampled(t.cutter());
        std::uniform_real_distribution<double> rho(0.0, t.radius() + 2.0), h(-2.0, t.flute_length + 2.0);
        for (int n = 0; n < 400; ++n) {
            const double x = rho(rng), z = h(rng);
            EXPECT_NEAR(profile_sdf(t.cutter(), x, z), sampled.sdf(x, z), 2e-4)
                << tool_type_name(t.type) << " at rho=" << x << " h=" << z;
        }
    }
}

TEST(MillTool, BallTipIsASphereAndFlatBottomIsAPlane) {
    const Tool ball = ball_end_mill(6, 10);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-4.0, 4.0), below(-3.0, 2.9);
    for (int n = 0; n < 200; ++n) {
        const Vec3d p(u(rng), u(rng), below(rng));  // below the sphere's centre
        if (p.x == 0 && p.y == 0) continue;
        EXPECT_NEAR(cutter_sdf(ball, p), glm::length(p - Vec3d(0, 0, 3)) - 3.0, 1e-12);
    }
    const Tool flat = flat_end_mill(6, 10);
    EXPECT_DOUBLE_EQ(cutter_sdf(flat, Vec3d(1.0, 1.0, -0.25)), 0.25);   // under the flat bottom
    EXPECT_DOUBLE_EQ(cutter_sdf(flat, Vec3d(0.5, 0.0, 0.1)), -0.1);     // just above it
    EXPECT_DOUBLE_EQ(cutter_sdf(flat, Vec3d(4.0, 0.0, 5.0)), 1.0);      // beside the flutes
    EXPECT_DOUBLE_EQ(cutter_sdf(flat, Vec3d(0.0, 0.0, 5.0)), -3.0);     // on the axis, mid-height
    EXPECT_NEAR(cutter_sdf(flat, Vec3d(4.0, 0.0, -1.0)), std::sqrt(2.0), 1e-15);  // off the edge
}

TEST(MillTool, GradientMatchesFiniteDifferences) {
    const Tool bull = bull_nose_mill(8, 1.5, 12);
    const Profile pr = bull.cutter();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> rho(0.01, 6.0), h(-2.0, 14.0);
    const double e = 1e-6;
    int checked = 0;
    for (int n = 0; n < 500; ++n) {
        const double x = rho(rng), z = h(rng);
        const ProfileDistance d = profile_distance(pr, x, z);
        EXPECT_NEAR(d.value, profile_sdf(pr, x, z), 1e-14);
        const double gx = (profile_sdf(pr, x + e, z) - profile_sdf(pr, x - e, z)) / (2 * e);
        const double gz = (profile_sdf(pr, x, z + e) - profile_sdf(pr, x, z - e)) / (2 * e);
        // Away from the medial axis (where the gradient jumps) the two agree.
        if (std::abs(glm::length(Vec2d(gx, gz)) - 1.0) > 1e-4) continue;
        EXPECT_NEAR(d.gradient.x, gx, 1e-4) << x << " " << z;
        EXPECT_NEAR(d.gradient.y, gz, 1e-4) << x << " " << z;
        ++checked;
    }
    EXPECT_GT(checked, 400);
}

TEST(MillTool, ProfileDistanceIsMonotoneInRho) {
    // What the closed form for horizontal moves relies on.
    const Tool tools[] = {flat_end_mill(6, 10), ball_end_mill(6, 10), bull_nose_mill(8, 1.5, 12)};
    for (const Tool& t : tools)
        for (double h = -2.0; h <= 14.0; h += 0.37) {
            double last = -1e300;
            for (double rho = 0.0; rho <= 7.0; rho += 0.01) {
                const double v = profile_sdf(t.cutter(), rho, h);
                EXPECT_GE(v, last - 1e-15) << tool_type_name(t.type) << " h=" << h << " rho=" << rho;
                last = v;
            }
        }
}

TEST(MillTool, ShankAndHolderSitAboveTheFlutes) {
    Tool t = flat_end_mill(6, 10);
    t.shank_diameter = 8;
    t.shank_length = 20;
    EXPECT_TRUE(std::isinf(holder_sdf(t, Vec3d(0, 0, 40))));
    t.holder_diameter = 40;
    t.holder_length = 30;
    validate_tool(t);
    EXPECT_DOUBLE_EQ(shank_sdf(t, Vec3d(5.0, 0, 15)), 1.0);
    EXPECT_DOUBLE_EQ(shank_sdf(t, Vec3d(0, 0, 9)), 1.0);          // below the shank: the flutes
    EXPECT_DOUBLE_EQ(holder_sdf(t, Vec3d(0, 0, 29)), 1.0);        // holder starts at 10 + 20
    EXPECT_DOUBLE_EQ(holder_sdf(t, Vec3d(25, 0, 45)), 5.0);
    EXPECT_DOUBLE_EQ(t.length(), 60.0);
    EXPECT_DOUBLE_EQ(t.max_radius(), 20.0);
}

TEST(MillTool, ValidationNamesTheRule) {
    auto message = [](Tool t) {
        try {
            validate_tool(t);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    Tool bull = bull_nose_mill(6, 1, 10);
    bull.corner_radius = 3;
    EXPECT_NE(message(bull).find("corner_radius must be in (0, diameter/2) = (0, 3)"), std::string::npos) << message(bull);
    Tool ball = ball_end_mill(6, 10);
    ball.corner_radius = 2;
    EXPECT_NE(message(ball).find("corner_radius = diameter/2 = 3"), std::string::npos) << message(ball);
    ball.corner_radius = 3;
    ball.flute_length = 2;
    EXPECT_NE(message(ball).find("shorter than the corner radius"), std::string::npos) << message(ball);
    Tool flat = flat_end_mill(6, 10);
    flat.holder_diameter = 30;
    EXPECT_NE(message(flat).find("holder_diameter and holder_length must be given together"), std::string::npos);
    flat.holder_diameter = 0;
    flat.shank_length = -1;
    EXPECT_NE(message(flat).find("shank_length must be positive, got -1"), std::string::npos) << message(flat);
    EXPECT_THROW(flat_end_mill(0, 10), Error);
    EXPECT_THROW(bull_nose_mill(6, 0, 10), Error);
}
