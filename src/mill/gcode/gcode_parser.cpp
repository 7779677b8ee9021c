// The G-code reader: lines to words (gcode_lexer.cpp), words to a block of codes and values,
// the block run against the modal state in the RS274/NGC order, each line all or nothing (a
// skipped line changes no mode). docs/gcode.md documents what is accepted.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "gcode_detail.h"
#include "gcode_lexer.h"
#include "voxray/core/error.h"

namespace voxray::mill {
using namespace gcode_detail;

namespace {

constexpr double kMmPerInch = 25.4;
constexpr double kSamePoint = 1e-7;  // mm: end points closer than this in the plane are one point
constexpr const char* kValueLetters = "FHIJKNOPRSTXYZ";

enum class Motion { none, rapid, linear, cw, ccw };

struct State {
    Motion motion = Motion::none;
    int plane = 17;
    double mm_per_unit = 1.0;  // G21; G20 makes it 25.4
    bool incremental = false;  // G91
    bool arc_centre_absolute = false;  // G90.1
    int work = 54;
    int length_offset = 0;     // H while G43 is on
    double feed = 0.0;         // mm/min
    double speed = 0.0;        // the last S
    bool spindle_on = false;
    int prepared_tool = 0, tool = 0;
    Vec3d pos{0.0};
};

struct Code {
    int code10 = 0, col = 0;
};

// One line's words by role.
struct Block {
    std::vector<Code> g, m;
    bool has[26] = {};
    double value[26] = {};
    int col[26] = {};

    bool given(char c) const { return has[c - 'A']; }
    double operator[](char c) const { return value[c - 'A']; }
    int col_of(char c) const { return col[c - 'A']; }
    const Code* g_in(int group) const {
        for (const Code& c : g)
            if (g_group(c.code10) == group) return &c;
        return nullptr;
    }
    const Code* m_of(int code10) const {
        for (const Code& c : m)
            if (c.code10 == code10) return &c;
        return nullptr;
    }
};

int code10_of(const Word& w) {
    const double scaled = w.value * 10.0;
    const double rounded = std::round(scaled);
    if (w.value < 0 || std::abs(scaled - rounded) > 1e-6 || rounded > 1e6)
        throw LineError(w.col, std::string(1, w.letter) + ": not a code number");
    return int(rounded);
}

std::string plain(double v) {
    char text[48];
    std::snprintf(text, sizeof text, "%.10g", v);
    return text;
}

int whole(const Block& b, char c) {
    const double v = b[c];
    if (v < 0 || v != std::floor(v) || v > 1e8)
        throw LineError(b.col_of(c), std::string(1, c) + ": expected a whole number from 0 to 100000000, got " + plain(v));
    return int(v);
}

Block make_block(const std::vector<Word>& words) {
    Block b;
    for (const Word& w : words) {
        if (w.letter == 'G' || w.letter == 'M') {
            const int code10 = code10_of(w);
            const int group = w.letter == 'G' ? g_group(code10) : m_group(code10);
            if (group < 0) throw LineError(w.col, w.letter == 'G' ? unsupported_g(code10) : unsupported_m(code10));
            auto& list = w.letter == 'G' ? b.g : b.m;
            for (const Code& other : list) {
                const int other_group = w.letter == 'G' ? g_group(other.code10) : m_group(other.code10);
                if (other_group == group)
                    throw LineError(w.col, code_name(w.letter, code10) + " and " + code_name(w.letter, other.code10) +
                                               " on one line: they are of one modal group");
            }
            list.push_back({code10, w.col});
            continue;
        }
        if (w.letter == 'A' || w.letter == 'B' || w.letter == 'C' || w.letter == 'U' || w.letter == 'V' || w.letter == 'W')
            throw LineError(w.col, std::string("axis ") + w.letter + " is not supported (3-axis milling: X, Y, Z)");
        if (std::string_view(kValueLetters).find(w.letter) == std::string_view::npos)
            throw LineError(w.col, std::string("letter ") + w.letter +
                                       " is not in the accepted subset (F G H I J K M N O P R S T X Y Z)");
        const int i = w.letter - 'A';
        if (b.has[i]) throw LineError(w.col, std::string(1, w.letter) + " given twice on one line");
        b.has[i] = true;
        b.value[i] = w.value;
        b.col[i] = w.col;
    }
    return b;
}

double radius_tolerance(double r) { return std::max(0.002, 1e-4 * r); }

std::string mm(double v) {
    char text[48];
    std::snprintf(text, sizeof text, "%.4f mm", v);
    return text;
}

// Runs one line against a copy of the state; the caller keeps the copy only if nothing throws.
class LineRunner {
public:
    LineRunner(const Block& b, State& s, const GcodeOptions& o, int line) : b(b), s(s), o(o), line(line) {}

    // The line's move, if it has one, and whether it changes tools (M6); returns true at M2/M30.
    bool run(std::optional<Move>& moved, bool& tool_changed) {
        // The units first: this line's F and coordinates are read in them.
        if (const Code* c = b.g_in(6)) s.mm_per_unit = c->code10 == 200 ? kMmPerInch : 1.0;
        if (b.given('F')) {
            if (b['F'] < 0) throw LineError(b.col_of('F'), "F: the feed must be >= 0");
            s.feed = b['F'] * s.mm_per_unit;
        }
        if (b.given('S')) {
            if (b['S'] < 0) throw LineError(b.col_of('S'), "S: the spindle speed must be >= 0");
            s.speed = b['S'];
        }
        if (b.given('T')) s.prepared_tool = whole(b, 'T');
        if (b.m_of(60)) {
            s.tool = s.prepared_tool;
            tool_changed = true;
        }
        if (b.m_of(30) || b.m_of(40)) s.spindle_on = true;
        if (b.m_of(50)) s.spindle_on = false;
        set_modes();  // after M6, so that G43 without H takes the new tool's number
        check_words_have_a_use();
        moved = move();
        return b.m_of(20) || b.m_of(300);
    }

private:
    void set_modes() {
        if (const Code* c = b.g_in(2)) s.plane = c->code10 / 10;
        if (const Code* c = b.g_in(8)) s.length_offset = c->code10 == 430 ? (b.given('H') ? whole(b, 'H') : s.tool) : 0;
        if (const Code* c = b.g_in(12)) s.work = c->code10 / 10;
        if (const Code* c = b.g_in(3)) s.incremental = c->code10 == 910;
        if (const Code* c = b.g_in(4)) s.arc_centre_absolute = c->code10 == 901;
        if (const Code* c = b.g_in(1)) {
            static constexpr Motion kinds[] = {Motion::rapid, Motion::linear, Motion::cw, Motion::ccw};
            s.motion = c->code10 == 800 ? Motion::none : kinds[c->code10 / 10];
        }
        if (b.given('N')) whole(b, 'N');
        if (b.given('O')) whole(b, 'O');
    }

    bool arc() const { return s.motion == Motion::cw || s.motion == Motion::ccw; }
    bool axes_given() const { return b.given('X') || b.given('Y') || b.given('Z'); }

    void check_words_have_a_use() const {
        const Code* non_modal = b.g_in(0);
        const bool dwell = non_modal && non_modal->code10 == 40;
        const Code* path = b.g_in(13);
        if (b.given('P') && !dwell && !(path && path->code10 == 640))
            throw LineError(b.col_of('P'), "P is only read with G4 (dwell) or G64");
        if (dwell && !b.given('P')) throw LineError(non_modal->col, "G4 (dwell) needs P (its time)");
        if (dwell && b.given('P') && b['P'] < 0) throw LineError(b.col_of('P'), "P: the dwell must be >= 0");
        const Code* length = b.g_in(8);
        if (b.given('H') && !(length && length->code10 == 430)) throw LineError(b.col_of('H'), "H is only read with G43");
        for (char c : {'I', 'J', 'K', 'R'})
            if (b.given(c) && !arc())
                throw LineError(b.col_of(c), std::string(1, c) + " is only read by arcs (G2, G3), and no arc mode is in effect");
        for (char c : {'X', 'Y', 'Z'}) {
            if (!b.given(c)) continue;
            if (dwell) throw LineError(b.col_of(c), "G4 (dwell) takes no axis words");
            if (s.motion == Motion::none) {
                const Code* motion = b.g_in(1);
                throw LineError(b.col_of(c), std::string(1, c) + ": no motion mode (G0, G1, G2, G3) is in effect" +
                                                 (motion ? " (G80 cancels it)" : ""));
            }
        }
    }

    int motion_col() const {
        if (const Code* c = b.g_in(1)) return c->col;
        for (char c : {'X', 'Y', 'Z', 'I', 'J', 'K', 'R'})
            if (b.given(c)) return b.col_of(c);
        return 1;
    }

    std::optional<Move> move() {
        const Code* non_modal = b.g_in(0);
        const bool machine = non_modal && non_modal->code10 == 530;
        const bool centre_given = b.given('I') || b.given('J') || b.given('K') || b.given('R');
        if (machine) {
            if (s.incremental) throw LineError(non_modal->col, "G53 (machine coordinates) needs G90, not G91");
            if (arc()) throw LineError(non_modal->col, "G53 (machine coordinates) moves with G0 or G1 only, not arcs");
        }
        if (!axes_given() && !(arc() && centre_given)) return std::nullopt;
        const auto found = o.work_offsets.find(s.work);
        const Vec3d offset = machine || found == o.work_offsets.end() ? Vec3d(0.0) : found->second;
        Move m;
        m.from = s.pos;
        m.to = s.pos;
        for (int a = 0; a < 3; ++a) {
            const char c = char('X' + a);
            if (!b.given(c)) continue;
            m.to[a] = s.incremental ? s.pos[a] + b[c] * s.mm_per_unit : b[c] * s.mm_per_unit + offset[a];
        }
        m.plane = s.plane;
        m.feed = s.feed;
        m.spindle = s.spindle_on ? s.speed : 0.0;
        m.tool = s.tool;
        m.length_offset = s.length_offset;
        m.line = line;
        if (arc()) {
            m.kind = s.motion == Motion::cw ? MoveKind::arc_cw : MoveKind::arc_ccw;
            place_arc(m, offset);
        } else {
            m.kind = s.motion == Motion::rapid ? MoveKind::rapid : MoveKind::linear;
            if (m.to == m.from) return std::nullopt;  // nothing moves
        }
        s.pos = m.to;
        return m;
    }

    // The centre and sweep of an arc whose from, to and kind are set.
    void place_arc(Move& m, const Vec3d& offset) const {
        const PlaneAxes p = plane_axes(s.plane);
        const char u_letter = "IJK"[p.u], v_letter = "IJK"[p.v], n_letter = "IJK"[p.n];
        const char* plane_name = s.plane == 17 ? "G17 (XY)" : s.plane == 18 ? "G18 (ZX)" : "G19 (YZ)";
        const int col = motion_col();
        const double du = m.to[p.u] - m.from[p.u], dv = m.to[p.v] - m.from[p.v];
        const double chord = std::hypot(du, dv);
        const bool ccw = m.kind == MoveKind::arc_ccw;
        const std::string centre_words = std::string(1, u_letter) + " and " + v_letter;
        if (b.given(n_letter))
            throw LineError(b.col_of(n_letter), std::string(1, n_letter) + " is not used by a " + plane_name +
                                                    " arc (its centre is given by " + centre_words + ")");
        const bool ijk = b.given(u_letter) || b.given(v_letter);
        if (ijk && b.given('R')) throw LineError(b.col_of('R'), "give either R or " + centre_words + ", not both");
        if (!ijk && !b.given('R'))
            throw LineError(col, std::string("arc without a centre: give ") + centre_words + " (" + plane_name + ") or R");
        double cu = 0.0, cv = 0.0;
        if (ijk) {
            if (s.arc_centre_absolute && !(b.given(u_letter) && b.given(v_letter)))
                throw LineError(col, "G90.1 (absolute arc centres) needs both " + centre_words);
            const double i = b.given(u_letter) ? b[u_letter] * s.mm_per_unit : 0.0;
            const double j = b.given(v_letter) ? b[v_letter] * s.mm_per_unit : 0.0;
            cu = s.arc_centre_absolute ? i + offset[p.u] : m.from[p.u] + i;
            cv = s.arc_centre_absolute ? j + offset[p.v] : m.from[p.v] + j;
            const double r0 = std::hypot(m.from[p.u] - cu, m.from[p.v] - cv);
            const double r1 = std::hypot(m.to[p.u] - cu, m.to[p.v] - cv);
            if (r0 < kSamePoint) throw LineError(col, "arc of radius zero: the centre is the start point");
            if (std::abs(r0 - r1) > radius_tolerance(r0))
                throw LineError(col, "arc start radius " + mm(r0) + " and end radius " + mm(r1) + " differ by " +
                                         mm(std::abs(r0 - r1)) + ", more than the tolerance max(0.002 mm, 1e-4 * radius) = " +
                                         mm(radius_tolerance(r0)));
        } else {
            if (chord < kSamePoint)
                throw LineError(b.col_of('R'), "an R arc cannot end where it starts (a full circle needs " + centre_words + ")");
            double r = std::abs(b['R']) * s.mm_per_unit;
            const double half = 0.5 * chord;
            if (r < half) {
                if (half - r > radius_tolerance(half))
                    throw LineError(b.col_of('R'), "R: radius " + mm(r) + " is too small for the chord of " + mm(chord) +
                                                       " from start to end; it must be at least " + mm(half));
                r = half;
            }
            const double h = std::sqrt(std::max(0.0, r * r - half * half));
            // Left of the chord's direction; a counter-clockwise arc of at most half a turn (R > 0)
            // has its centre there.
            const double left_u = -dv / chord, left_v = du / chord;
            const double side = (ccw ? 1.0 : -1.0) * (b['R'] < 0 ? -1.0 : 1.0);
            cu = m.from[p.u] + 0.5 * du + side * h * left_u;
            cv = m.from[p.v] + 0.5 * dv + side * h * left_v;
        }
        m.centre = m.from;
        m.centre[p.u] = cu;
        m.centre[p.v] = cv;
        const double a0 = std::atan2(m.from[p.v] - cv, m.from[p.u] - cu);
        const double a1 = std::atan2(m.to[p.v] - cv, m.to[p.u] - cu);
        double turn = ccw ? a1 - a0 : a0 - a1;  // the positive angle in the arc's own direction
        while (turn <= 0.0) turn += 2.0 * kPi;
        while (turn > 2.0 * kPi) turn -= 2.0 * kPi;
        if (chord < kSamePoint) turn = 2.0 * kPi;  // I/J/K with the end at the start: a full circle
        m.sweep = ccw ? turn : -turn;
    }

    const Block& b;
    State& s;
    const GcodeOptions& o;
    int line;
};

}  // namespace

const char* to_string(MoveKind kind) {
    switch (kind) {
        case MoveKind::rapid: return "rapid";
        case MoveKind::linear: return "linear";
        case MoveKind::arc_cw: return "arc_cw";
        case MoveKind::arc_ccw: return "arc_ccw";
    }
    return "?";
}

GcodeProgram parse_gcode(const std::string& text, const std::string& file, const GcodeOptions& options) {
    GcodeProgram program;
    program.file = file;
    if (text.size() > kGcodeMaxTextBytes)
        throw Error(file + ": " + std::to_string(text.size()) + " bytes of G-code; programs are read up to 64 MiB (" +
                    std::to_string(kGcodeMaxTextBytes) + " bytes)");
    State state;
    state.pos = options.start;
    size_t begin = 0;
    int line = 0;
    while (begin < text.size()) {
        size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        const std::string_view source(text.data() + begin, end - begin);
        begin = end + 1;
        ++line;
        program.lines = line;
        State next = state;
        std::optional<Move> moved;
        bool tool_changed = false, ends = false;
        try {
            if (source.size() > kGcodeMaxLineChars)
                throw LineError(int(kGcodeMaxLineChars) + 1, "line of " + std::to_string(source.size()) +
                                                                 " characters; at most " +
                                                                 std::to_string(kGcodeMaxLineChars) + " are read");
            const Block block = make_block(lex_gcode_line(source));
            ends = LineRunner(block, next, options, line).run(moved, tool_changed);
        } catch (const LineError& e) {
            const SourceLoc where{file, line, e.col};
            if (!options.skip_unsupported) throw Error(where, e.what());
            if (program.warnings.size() < kGcodeMaxWarnings)
                program.warnings.push_back(where.str() + ": " + e.what() + "; line skipped");
            else ++program.warnings_dropped;
            continue;
        }
        state = next;
        if (moved) {
            if (program.moves.size() >= kGcodeMaxMoves)
                throw Error(SourceLoc{file, line, 0}, "more than " + std::to_string(kGcodeMaxMoves) +
                                                          " moves, the reader's cap (split the program)");
            program.moves.push_back(*moved);
        }
        if (tool_changed) program.tool_changes.push_back(state.tool);
        if (ends) {
            program.end_line = line;
            break;
        }
    }
    summarize(program);
    return program;
}

GcodeProgram read_gcode_file(const std::string& path, const GcodeOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path + ": no such file");
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": not a regular file");
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw Error(path + ": cannot read its size: " + ec.message());
    if (size > kGcodeMaxTextBytes)
        throw Error(path + ": " + std::to_string(size) + " bytes of G-code; programs are read up to 64 MiB (" +
                    std::to_string(kGcodeMaxTextBytes) + " bytes)");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw Error(path + ": cannot open for reading");
    std::string text(size, '\0');
    if (size && std::fread(text.data(), 1, size, f.get()) != size) throw Error(path + ": read error");
    return parse_gcode(text, path, options);
}

}  // namespace voxray::mill
