// The SVG charts are well-formed XML, draw one rect per bin at heights proportional to the
// counts, and refuse inconsistent input.
#include <cmath>
#include <regex>

#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/report/svg_charts.h"

using namespace voxray;
using namespace voxray::report;

namespace {

// A small XML well-formedness check, enough for generated SVG: balanced and properly nested
// tags, quoted attribute values, entities only as &name; or &#digits;, one root element.
// Returns "" when well-formed, else what is wrong and where.
std::string xml_problem(const std::string& xml) {
    std::vector<std::string> open;
    int roots = 0;
    size_t i = 0;
    auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == ':' || c == '_'; };
    auto at = [&] { return " at offset " + std::to_string(i); };
    auto entity_ok = [&](size_t amp) {
        const size_t semi = xml.find(';', amp);
        if (semi == std::string::npos || semi - amp > 10) return false;
        const std::string body = xml.substr(amp + 1, semi - amp - 1);
        return std::regex_match(body, std::regex("[a-z]+|#[0-9]+"));
    };
    while (i < xml.size()) {
        if (xml[i] == '&' && !entity_ok(i)) return "bad entity" + at();
        if (xml[i] != '<') {
            ++i;
            continue;
        }
        if (xml.compare(i, 4, "<!--") == 0) {
            i = xml.find("-->", i);
            if (i == std::string::npos) return "unclosed comment";
            i += 3;
            continue;
        }
        const bool closing = xml[i + 1] == '/';
        size_t j = i + (closing ? 2 : 1);
        const size_t name_start = j;
        while (j < xml.size() && name_char(xml[j])) ++j;
        const std::string name = xml.substr(name_start, j - name_start);
        if (name.empty()) return "tag without a name" + at();
        if (closing) {
            if (open.empty() || open.back() != name) return "</" + name + "> does not close <" + (open.empty() ? "" : open.back()) + ">" + at();
            open.pop_back();
            if (j >= xml.size() || xml[j] != '>') return "bad closing tag" + at();
            i = j + 1;
            continue;
        }
        // Attributes: name="value" (or 'value'), then > or />.
        for (;;) {
            while (j < xml.size() && std::isspace(static_cast<unsigned char>(xml[j]))) ++j;
            if (j >= xml.size()) return "unterminated tag <" + name + ">";
            if (xml[j] == '>' || xml.compare(j, 2, "/>") == 0) break;
            const size_t attr_start = j;
            while (j < xml.size() && name_char(xml[j])) ++j;
            if (j == attr_start || j + 1 >= xml.size() || xml[j] != '=' || (xml[j + 1] != '"' && xml[j + 1] != '\''))
                return "unquoted or malformed attribute in <" + name + ">" + at();
            const char quote = xml[j + 1];
            const size_t end = xml.find(quote, j + 2);
            if (end == std::string::npos) return "unterminated attribute value in <" + name + ">";
            for (size_t k = j + 2; k < end; ++k) {
                if (xml[k] == '<') return "'<' inside an attribute of <" + name + ">";
                if (xml[k] == '&' && !entity_ok(k)) return "bad entity in an attribute of <" + name + ">";
            }
            j = end + 1;
        }
        if (open.empty()) ++roots;
        if (xml[j] == '>') {
            open.push_back(name);
            i = j + 1;
        } else {
            i = j + 2;
        }
    }
    if (!open.empty()) return "<" + open.back() + "> is never closed";
    if (roots != 1) return std::to_string(roots) + " root elements";
    return "";
}

size_t count(const std::string& s, const std::string& what) {
    size_t n = 0;
    for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + what.size())) ++n;
    return n;
}

// The height="..." of every <rect class="bin">, in order.
std::vector<double> bin_heights(const std::string& svg) {
    std::vector<double> out;
    const std::regex bin("<rect class=\"bin\"[^>]* height=\"([0-9.]+)\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bin); it != std::sregex_iterator(); ++it)
        out.push_back(std::stod((*it)[1]));
    return out;
}

HistogramChart deviation_histogram() {
    HistogramChart chart;
    chart.edges = {-0.5, -0.3, -0.1, 0.1, 0.3, 0.5};
    chart.counts = {2, 10, 40, 20, 0};
    chart.band = std::make_pair(-0.2, 0.2);
    chart.x_label = "signed deviation (mm)";
    chart.y_label = "area (mm\u00b2)";
    chart.title = "Deviation <mesh - voxels> & band";
    return chart;
}

}  // namespace

TEST(ReportSvg, TheXmlCheckerCatchesBrokenMarkup) {
    EXPECT_EQ(xml_problem("<svg><g><rect x=\"1\"/></g></svg>"), "");
    EXPECT_NE(xml_problem("<svg><g></svg>"), "");
    EXPECT_NE(xml_problem("<svg><rect x=1/></svg>"), "");
    EXPECT_NE(xml_problem("<svg>a & b</svg>"), "");
    EXPECT_NE(xml_problem("<svg/><svg/>"), "");
}

TEST(ReportSvg, HistogramIsWellFormedWithOneRectPerBin) {
    const std::string svg = svg_histogram(deviation_histogram());
    EXPECT_EQ(xml_problem(svg), "") << svg;
    EXPECT_EQ(count(svg, "<rect class=\"bin\""), 5u);
    EXPECT_EQ(count(svg, "<rect class=\"band\""), 1u);
    EXPECT_NE(svg.find("Deviation &lt;mesh - voxels&gt; &amp; band"), std::string::npos);
    EXPECT_NE(svg.find("width=\"640\" height=\"260\""), std::string::npos);
}

TEST(ReportSvg, BarHeightsAreProportionalToCounts) {
    const HistogramChart chart = deviation_histogram();
    const std::vector<double> h = bin_heights(svg_histogram(chart));
    ASSERT_EQ(h.size(), chart.counts.size());
    EXPECT_EQ(h[4], 0.0);  // an empty bin is still drawn, with no height
    for (size_t i = 0; i < h.size(); ++i) EXPECT_NEAR(h[i] / h[2], chart.counts[i] / 40.0, 0.002) << "bin " << i;
}

TEST(ReportSvg, HistogramWithoutBandOrTitleAndWithBinColours) {
    HistogramChart chart = deviation_histogram();
    chart.band.reset();
    chart.title.clear();
    chart.bin_colours = {"#2166ac", "#67a9cf", "#f7f7f7", "#ef8a62", "#b2182b"};
    const std::string svg = svg_histogram(chart, 400, 200);
    EXPECT_EQ(xml_problem(svg), "") << svg;
    EXPECT_EQ(count(svg, "class=\"band\""), 0u);
    EXPECT_EQ(count(svg, "<title>"), 5u);  // the bins' tooltips only
    for (const std::string& c : chart.bin_colours) EXPECT_EQ(count(svg, "fill=\"" + c + "\""), 1u) << c;
}

TEST(ReportSvg, AllEmptyHistogramStillDraws) {
    HistogramChart chart;
    chart.edges = {0, 1, 2};
    chart.counts = {0, 0};
    const std::string svg = svg_histogram(chart);
    EXPECT_EQ(xml_problem(svg), "") << svg;
    EXPECT_EQ(bin_heights(svg), (std::vector<double>{0, 0}));
}

TEST(ReportSvg, HistogramRefusesInconsistentInput) {
    HistogramChart chart = deviation_histogram();
    chart.counts.pop_back();
    EXPECT_THROW(svg_histogram(chart), Error);
    chart = deviation_histogram();
    chart.edges[2] = chart.edges[1];
    EXPECT_THROW(svg_histogram(chart), Error);
    chart = deviation_histogram();
    chart.bin_colours = {"red"};
    EXPECT_THROW(svg_histogram(chart), Error);
    chart = deviation_histogram();
    chart.counts[0] = -1;
    EXPECT_THROW(svg_histogram(chart), Error);
    EXPECT_THROW(svg_histogram(deviation_histogram(), 50, 30), Error);
}

TEST(ReportSvg, ColourLegendIsWellFormedWithItsStopsAndBand) {
    ColourLegend legend;
    legend.stops = {{-0.5, "#2166ac"}, {0.0, "#f7f7f7"}, {0.5, "#b2182b"}};
    legend.units = "mm";
    legend.band = std::make_pair(-0.1, 0.1);
    const std::string svg = svg_colour_legend(legend);
    EXPECT_EQ(xml_problem(svg), "") << svg;
    EXPECT_EQ(count(svg, "<stop "), 3u);
    EXPECT_NE(svg.find("offset=\"50%\" stop-color=\"#f7f7f7\""), std::string::npos) << svg;
    EXPECT_EQ(count(svg, "class=\"band\""), 1u);
    EXPECT_NE(svg.find(">mm</text>"), std::string::npos);
}

TEST(ReportSvg, TwoLegendsOnOnePageHaveDistinctGradientIds) {
    ColourLegend a, b;
    a.stops = {{0, "black"}, {1, "white"}};
    b.stops = {{0, "blue"}, {1, "red"}};
    const std::regex id("id=\"([^\"]+)\"");
    std::smatch ma, mb;
    const std::string sa = svg_colour_legend(a), sb = svg_colour_legend(b);
    ASSERT_TRUE(std::regex_search(sa, ma, id));
    ASSERT_TRUE(std::regex_search(sb, mb, id));
    EXPECT_NE(ma[1], mb[1]);
    EXPECT_EQ(sa, svg_colour_legend(a));  // and the same legend gives the same text
}

TEST(ReportSvg, ColourLegendRefusesTooFewOrUnorderedStops) {
    ColourLegend legend;
    legend.stops = {{0, "black"}};
    EXPECT_THROW(svg_colour_legend(legend), Error);
    legend.stops = {{1, "black"}, {0, "white"}};
    EXPECT_THROW(svg_colour_legend(legend), Error);
}

// The scatter chart (sweep's Pareto chart, convergence charts): round ticks, log axes where the
// values span decades, labels that overlap nothing and stay inside the plot.
namespace {

std::vector<std::string> texts_of_class(const std::string& svg, const std::string& cls) {
    std::vector<std::string> out;
    const std::regex re("<text class=\"" + cls + "\"[^>]*>([^<]*)</text>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) out.push_back((*it)[1]);
    return out;
}

}  // namespace

TEST(SvgScatter, LinearAxesEndOnRoundTicks) {
    // Today's chart labelled the axis 0, 0.04902, 0.09804, ...: the ends were 1.1 x the maximum.
    ScatterChart c;
    c.x.label = "time (s)";
    c.y.label = "error";
    c.series.push_back({"runs", "#1f77b4", {{0.2, 0.0446, "a"}, {2.1, 0.0123, "b"}, {0.9, 0.0301, ""}}});
    ScatterLayout layout;
    const std::string svg = svg_scatter(c, 760, 480, &layout);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_FALSE(layout.x_log);
    EXPECT_FALSE(layout.y_log);
    std::vector<std::string> ticks = texts_of_class(svg, "tick x");
    const std::vector<std::string> y_ticks = texts_of_class(svg, "tick y");
    ticks.insert(ticks.end(), y_ticks.begin(), y_ticks.end());
    for (const std::string& t : ticks) {
        // 1-2-5 steps: each label is a multiple of a round step, printed with few digits.
        EXPECT_LE(t.size(), 5u) << t;
        const double v = std::stod(t);
        const double steps[] = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
        bool round = false;
        for (double s : steps) round = round || std::abs(v / s - std::round(v / s)) < 1e-6;
        EXPECT_TRUE(round) << t;
    }
    // Each axis ends on the first round tick beyond the largest value, and starts at 0.
    const std::vector<std::string> x_ticks = texts_of_class(svg, "tick x");
    ASSERT_GE(x_ticks.size(), 3u);
    ASSERT_GE(y_ticks.size(), 3u);
    const double x_step = std::stod(x_ticks[1]) - std::stod(x_ticks[0]), y_step = std::stod(y_ticks[1]) - std::stod(y_ticks[0]);
    EXPECT_EQ(std::stod(x_ticks.front()), 0.0);
    EXPECT_EQ(std::stod(y_ticks.front()), 0.0);
    EXPECT_GE(std::stod(x_ticks.back()), 2.1);
    EXPECT_LT(std::stod(x_ticks.back()), 2.1 + x_step);
    EXPECT_GE(std::stod(y_ticks.back()), 0.0446);
    EXPECT_LT(std::stod(y_ticks.back()), 0.0446 + y_step);
}

TEST(SvgScatter, LogAxesWhereValuesSpanDecades) {
    ScatterChart c;
    c.x.label = "samples per pixel";
    c.y.label = "RMSE";
    c.series.push_back({"uniform", "#1f77b4", {{4, 0.08, "4"}, {16, 0.04, "16"}, {64, 0.02, "64"}, {1024, 0.005, "1024"}}, true});
    ScatterLayout layout;
    const std::string svg = svg_scatter(c, 760, 480, &layout);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_TRUE(layout.x_log);   // 4 .. 1024: 2.4 decades
    EXPECT_FALSE(layout.y_log);  // 0.005 .. 0.08: 1.2 decades
    const std::vector<std::string> ticks = texts_of_class(svg, "tick x");
    for (const char* want : {"1", "10", "100", "1000", "10000"})
        EXPECT_NE(std::find(ticks.begin(), ticks.end(), want), ticks.end()) << want;
    EXPECT_NE(svg.find("samples per pixel (log scale)"), std::string::npos);
    // Asked for, a log y axis of less than three decades gets 1, 2, 5 ticks.
    c.y.scale = AxisScale::log;
    const std::string svg2 = svg_scatter(c, 760, 480, &layout);
    EXPECT_TRUE(layout.y_log);
    const std::vector<std::string> t2 = texts_of_class(svg2, "tick y");
    for (const char* want : {"0.001", "0.002", "0.005", "0.01", "0.02", "0.05", "0.1"})
        EXPECT_NE(std::find(t2.begin(), t2.end(), want), t2.end()) << want;
    // Zero on a log axis is refused.
    c.series[0].points.push_back({8, 0.0, "zero"});
    EXPECT_THROW(svg_scatter(c), Error);
}

TEST(SvgScatter, LabelsNeverOverlapOrLeaveThePlot) {
    // 40 long labels in a cluster and a point at the right edge (today's label ran off there).
    ScatterChart c;
    c.x.label = "time (s)";
    c.y.label = "error";
    ScatterSeries s{"runs", "#1f77b4", {}};
    for (int i = 0; i < 40; ++i)
        s.points.push_back({1.0 + 0.03 * (i % 7), 1.0 + 0.05 * (i / 7), "volume.step=0." + std::to_string(i) + " render.refinement=none"});
    s.points.push_back({10.0, 0.2, "volume.filter=catmull-rom (the slowest)"});
    c.series.push_back(s);
    ScatterLayout layout;
    const std::string svg = svg_scatter(c, 760, 480, &layout);
    EXPECT_EQ(xml_problem(svg), "");
    const size_t placed = layout.labels.size();
    std::printf("%zu labels placed, %d hidden\n", placed, layout.hidden_labels);
    EXPECT_EQ(placed + size_t(layout.hidden_labels), 41u);
    EXPECT_EQ(texts_of_class(svg, "label").size(), placed);
    EXPECT_GE(placed, 5u) << "a cluster still gets some labels";
    EXPECT_GT(layout.hidden_labels, 0) << "40 long labels cannot all fit around one cluster";
    for (size_t i = 0; i < placed; ++i) {
        EXPECT_TRUE(layout.labels[i].inside(layout.plot)) << "label " << i << " leaves the plot";
        for (size_t j = i + 1; j < placed; ++j) EXPECT_FALSE(layout.labels[i].overlaps(layout.labels[j])) << i << " and " << j;
        for (const ChartRect& m : layout.markers) EXPECT_FALSE(layout.labels[i].overlaps(m)) << "label " << i << " covers a point";
    }
    // The point at the right edge is labelled on its left, inside the plot.
    EXPECT_NE(svg.find(">volume.filter=catmull-rom (the slowest)<"), std::string::npos);
    // Every point keeps its label as a tooltip.
    EXPECT_NE(svg.find("<title>volume.step=0.39 render.refinement=none: (1.12, 1.25)</title>"), std::string::npos);
}
