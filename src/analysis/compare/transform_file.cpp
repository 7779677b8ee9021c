#include "voxray/analysis/compare/transform_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

struct Number {
    double value;
    int line, col;
};

// The numbers of one line from column `from` (0-based), with their columns; throws on a word
// that is not a number.
std::vector<Number> numbers_of(const std::string& line, size_t from, int line_no, const std::string& name) {
    std::vector<Number> out;
    size_t i = from;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) ++i;
        if (i >= line.size() || line[i] == '#') break;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',' && line[j] != '\r' && line[j] != '#') ++j;
        const std::string word = line.substr(i, j - i);
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size() || errno == ERANGE || !std::isfinite(v))
            throw Error(SourceLoc{name, line_no, int(i) + 1}, "expected a finite number, got '" + word + "'");
        out.push_back({v, line_no, int(i) + 1});
        i = j;
    }
    return out;
}

Mat4d plain_matrix(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    std::string line;
    std::vector<std::vector<Number>> rows;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        std::vector<Number> r = numbers_of(line, 0, line_no, name);
        if (r.empty()) continue;
        if (r.size() != 4)
            throw Error(SourceLoc{name, line_no, r.front().col},
                        "a row of the matrix has 4 numbers, this one has " + std::to_string(r.size()));
        if (rows.size() == 4) throw Error(SourceLoc{name, line_no, r.front().col}, "more than 4 rows: a 4x4 matrix is expected");
        rows.push_back(std::move(r));
    }
    if (rows.size() < 3)
        throw Error(SourceLoc{name, line_no + 1, 1}, "expected a 4x4 (or 3x4) matrix, found " + std::to_string(rows.size()) + " rows");
    Mat4d m(1.0);
    for (int r = 0; r < int(rows.size()); ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = rows[size_t(r)][size_t(c)].value;  // GLM: m[column][row]
    if (rows.size() == 4) {
        const auto& last = rows[3];
        if (last[0].value != 0 || last[1].value != 0 || last[2].value != 0 || last[3].value != 1)
            throw Error(SourceLoc{name, last[0].line, last[0].col},
                        "the last row must be 0 0 0 1 (an affine transform; projective ones mean nothing for a mesh)");
    }
    return m;
}

Mat3d rotation_about(int axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3d m(1.0);
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    m[a][a] = c, m[b][b] = c, m[a][b] = s, m[b][a] = -s;  // column a is (.., c, s) in rows a, b
    return m;
}

Mat3d versor_rotation(const Number* v, const std::string& name) {
    const double x = v[0].value, y = v[1].value, z = v[2].value, n2 = x * x + y * y + z * z;
    if (n2 > 1.0 + 1e-9) throw Error(SourceLoc{name, v[0].line, v[0].col}, "a versor's vector part must have length <= 1");
    const double w = std::sqrt(std::max(0.0, 1.0 - n2));
    return Mat3d(glm::mat3_cast(glm::dquat(w, x, y, z)));
}

// The inverse of p -> a p + offset.
Mat4d affine_inverse(const Mat3d& a, const Vec3d& offset) {
    const Mat3d inv = glm::inverse(a);
    Mat4d m(inv);
    m[3] = glm::dvec4(-(inv * offset), 1.0);
    return m;
}

// "#Insight Transform File V1.0": the first transform's type, Parameters and FixedParameters.
Mat4d itk_transform(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    std::string line, type;
    std::vector<Number> params, fixed;
    int line_no = 0, type_line = 0, params_line = 0;
    bool have_params = false, have_fixed = false;
    while (std::getline(in, line)) {
        ++line_no;
        auto key = [&](const char* k) { return line.rfind(k, 0) == 0; };
        if (key("Transform:")) {
            if (!type.empty()) break;  // only the first transform of a composite file
            std::istringstream t(line.substr(10));
            t >> type;
            type_line = line_no;
        } else if (key("Parameters:") && !have_params) {
            params = numbers_of(line, 11, line_no, name), have_params = true, params_line = line_no;
        } else if (key("FixedParameters:") && !have_fixed) {
            fixed = numbers_of(line, 16, line_no, name), have_fixed = true;
        }
    }
    if (type.empty()) throw Error(SourceLoc{name, line_no, 1}, "an ITK transform file without a 'Transform:' line");
    if (!have_params) throw Error(SourceLoc{name, line_no, 1}, "an ITK transform file without 'Parameters:'");
    const std::string base = type.substr(0, type.find('_'));
    const bool three_d = type.size() > base.size() && (type.substr(base.size()) == "_double_3_3" || type.substr(base.size()) == "_float_3_3");
    if (!three_d)
        throw Error(SourceLoc{name, type_line, 12}, "transform type '" + type + "': a 3-D transform (_double_3_3) is expected");
    auto need = [&](size_t n) {
        if (params.size() != n)
            throw Error(SourceLoc{name, params_line, 1}, type + " has " + std::to_string(n) + " parameters, the file gives " +
                                                         std::to_string(params.size()));
    };
    Mat3d a(1.0);
    Vec3d t(0.0);
    if (base == "AffineTransform" || base == "MatrixOffsetTransformBase") {
        need(12);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[c][r] = params[size_t(3 * r + c)].value;
        t = Vec3d(params[9].value, params[10].value, params[11].value);
    } else if (base == "Euler3DTransform") {
        need(6);
        // ITK's default order is Z X Y (R = Rz Rx Ry); a fourth fixed parameter 1 asks for Z Y X.
        const bool zyx = fixed.size() >= 4 && fixed[3].value != 0;
        const Mat3d rx = rotation_about(0, params[0].value), ry = rotation_about(1, params[1].value),
                    rz = rotation_about(2, params[2].value);
        a = zyx ? rz * ry * rx : rz * rx * ry;
        t = Vec3d(params[3].value, params[4].value, params[5].value);
    } else if (base == "VersorRigid3DTransform") {
        need(6);
        a = versor_rotation(params.data(), name);
        t = Vec3d(params[3].value, params[4].value, params[5].value);
    } else if (base == "Similarity3DTransform") {
        need(7);
        if (!(params[6].value > 0)) throw Error(SourceLoc{name, params[6].line, params[6].col}, "the scale must be > 0");
        a = params[6].value * versor_rotation(params.data(), name);
        t = Vec3d(params[3].value, params[4].value, params[5].value);
    } else {
        const std::string hint = did_you_mean(base, {"AffineTransform", "MatrixOffsetTransformBase", "Euler3DTransform",
                                                     "VersorRigid3DTransform", "Similarity3DTransform"});
        throw Error(SourceLoc{name, type_line, 12}, "transform type '" + type +
                                                        "' is not read (AffineTransform, MatrixOffsetTransformBase, Euler3DTransform, "
                                                        "VersorRigid3DTransform, Similarity3DTransform)" +
                                                        (hint.empty() ? "" : "; " + hint));
    }
    Vec3d centre(0.0);
    if (fixed.size() >= 3) centre = Vec3d(fixed[0].value, fixed[1].value, fixed[2].value);
    if (!(std::abs(glm::determinant(a)) > 1e-12)) throw Error(SourceLoc{name, params_line, 1}, "the transform's matrix is singular");
    // ITK: p -> A (p - c) + c + t, fixed -> moving; its inverse, built as an affine so the last
    // row stays exactly 0 0 0 1.
    return affine_inverse(a, centre + t - a * centre);
}

}  // namespace

Mat4d parse_transform_text(const std::string& text, const std::string& name) {
    if (text.rfind("#Insight Transform File", 0) == 0) return itk_transform(text, name);
    return plain_matrix(text, name);
}

Mat4d read_transform_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open the transform file");
    std::string text;
    char buffer[4096];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, size_t(in.gcount()));
        if (text.size() > (1u << 20)) throw Error(path + ": over 1 MiB: not a transform file");
    }
    return parse_transform_text(text, path);
}

std::string transform_file_text(const Mat4d& m, bool itk, const std::string& comment) {
    std::ostringstream s;
    s.precision(17);
    if (itk) {
        const Mat4d f = affine_inverse(Mat3d(m), Vec3d(m[3]));  // ITK's fixed -> moving direction
        s << "#Insight Transform File V1.0\n#Transform 0\nTransform: AffineTransform_double_3_3\nParameters:";
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) s << ' ' << f[c][r];
        s << ' ' << f[3][0] << ' ' << f[3][1] << ' ' << f[3][2] << "\nFixedParameters: 0 0 0\n";
        return s.str();
    }
    s << "# voxray: the mesh's motion in the volume's world (LPS, mm): p_world = M p_mesh\n";
    if (!comment.empty()) s << "# " << comment << "\n";
    for (int r = 0; r < 4; ++r) s << m[0][r] << ' ' << m[1][r] << ' ' << m[2][r] << ' ' << m[3][r] << '\n';
    return s.str();
}

void write_transform_file(const std::string& path, const Mat4d& m, const std::string& comment) {
    const bool itk = path.size() >= 4 && path.compare(path.size() - 4, 4, ".tfm") == 0;
    write_text_atomically(path, transform_file_text(m, itk, comment));
}

}  // namespace voxray
