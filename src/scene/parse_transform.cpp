#include "voxray/scene/parse_transform.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace voxray::scene {

std::optional<Mat4d> parse_transform(TableReader& r) {
    const bool any = r.has("matrix") || r.has("scale") || r.has("rotate") || r.has("translate");
    if (!any) return std::nullopt;
    if (r.has("matrix")) {
        if (r.has("scale") || r.has("rotate") || r.has("translate"))
            r.fail("matrix", "give either `matrix` or scale/rotate/translate, not both");
        const std::vector<double> m = *r.numbers("matrix", 16, 16);
        if (m[12] != 0.0 || m[13] != 0.0 || m[14] != 0.0 || m[15] != 1.0)
            r.fail("matrix", "the last row must be 0 0 0 1 (an affine transform)");
        Mat4d out(1.0);
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col) out[col][row] = m[size_t(row * 4 + col)];  // GLM is column-major
        if (std::abs(glm::determinant(Mat3d(out))) < 1e-12) r.fail("matrix", "is singular");
        return out;
    }
    Mat4d out(1.0);
    if (auto t = r.vec3("translate")) out = glm::translate(out, *t);
    if (auto rot = r.vec3("rotate")) {
        out = glm::rotate(out, glm::radians(rot->z), Vec3d(0, 0, 1));
        out = glm::rotate(out, glm::radians(rot->y), Vec3d(0, 1, 0));
        out = glm::rotate(out, glm::radians(rot->x), Vec3d(1, 0, 0));
    }
    if (auto s = r.vec3("scale", true)) {
        if (s->x == 0.0 || s->y == 0.0 || s->z == 0.0) r.fail("scale", "must not be 0");
        out = glm::scale(out, *s);
    }
    return out;
}

const std::vector<std::string>& unit_names() {
    static const std::vector<std::string> names = {"mm", "cm", "m", "in"};
    return names;
}

std::optional<double> mm_per_unit(const std::string& name) {
    if (name == "mm") return 1.0;
    if (name == "cm") return 10.0;
    if (name == "m") return 1000.0;
    if (name == "in") return 25.4;
    return std::nullopt;
}

double parse_units(TableReader& r, const char* key) {
    return *mm_per_unit(r.choice(key, unit_names()).value_or("mm"));
}

}  // namespace voxray::scene
