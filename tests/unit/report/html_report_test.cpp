// The report page: self-contained, images with alt and size, numeric columns marked, the
// load-check hooks present, and write() atomic.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "../film/film_test_util.h"
#include "voxray/core/error.h"
#include "voxray/report/embed.h"
#include "voxray/report/html_report.h"

using namespace voxray;
using namespace voxray::report;

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t count(const std::string& s, const std::string& what) {
    size_t n = 0;
    for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + what.size())) ++n;
    return n;
}

std::vector<uint8_t> tiny_png(int w, int h) {
    Film film(w, h, AovSet{});
    for (auto& p : film.rgba) p = Vec4f(0.2f, 0.4f, 0.6f, 1.f);
    return encode_png(film);
}

}  // namespace

TEST(HtmlReport, PageIsSelfContainedWithTheLoadCheck) {
    HtmlReport report("Compare <a> & b");
    report.paragraph("x < y");
    const std::string html = report.html();
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<title>Compare &lt;a&gt; &amp; b</title>"), std::string::npos);
    EXPECT_NE(html.find("<h1>Compare &lt;a&gt; &amp; b</h1>"), std::string::npos);
    EXPECT_NE(html.find("<p>x &lt; y</p>"), std::string::npos);
    EXPECT_NE(html.find("data-images-loaded=\"pending\""), std::string::npos);
    EXPECT_NE(html.find("id=\"voxray-report-status\""), std::string::npos);
    EXPECT_NE(html.find("<style>"), std::string::npos);
    // Nothing fetched: no external scripts, style sheets, images or fonts.
    EXPECT_EQ(html.find("src=\"http"), std::string::npos);
    EXPECT_EQ(html.find("href=\"http"), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("@import"), std::string::npos);
    EXPECT_EQ(html.find("url(http"), std::string::npos);
}

TEST(HtmlReport, ImagesCarryAltAndTheirSize) {
    HtmlReport report("images");
    report.image(tiny_png(300, 2), "front \"view\"", "The front view");
    report.images_row({{tiny_png(64, 48), "left", "Left"}, {tiny_png(5, 3), "right", "Right"}}, "Two views");
    const std::string html = report.html();
    EXPECT_EQ(count(html, "<img "), 3u);
    // 256 pixels wide or more: as is. Smaller: a whole multiple, at most 8x, pixelated.
    EXPECT_NE(html.find("alt=\"front &quot;view&quot;\" width=\"300\" height=\"2\">"), std::string::npos);
    EXPECT_NE(html.find("alt=\"left\" width=\"256\" height=\"192\" class=\"upscaled\">"), std::string::npos);
    EXPECT_NE(html.find("alt=\"right\" width=\"40\" height=\"24\" class=\"upscaled\">"), std::string::npos);
    EXPECT_EQ(count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), 3u);  // the PNG signature, base64
    EXPECT_NE(html.find("<figcaption>Two views</figcaption>"), std::string::npos);
}

TEST(HtmlReport, ImageNeedsAltTextAndAPng) {
    HtmlReport report("bad");
    EXPECT_THROW(report.image(tiny_png(2, 2), ""), Error);
    EXPECT_THROW(report.image(std::vector<uint8_t>{1, 2, 3}, "junk"), Error);
    std::vector<uint8_t> truncated = tiny_png(8, 8);
    truncated.resize(truncated.size() / 2);  // signature and IHDR intact, the rest cut off
    EXPECT_THROW(report.image(truncated, "half a PNG"), Error);
    EXPECT_THROW(report.images_row({{tiny_png(2, 2), "", ""}}), Error);
}

TEST(HtmlReport, NumericColumnsAreRightAlignedTextColumnsAreNot) {
    HtmlReport report("table");
    report.table({"view", "RMSE", "max |d|", "note"},
                 {{"front", "0.031", "1.5 mm", "ok"}, {"side", "-2e-3", "\u2014", "12"}, {"top", "1,024", "0.2 mm", "<b>"}},
                 "Per view");
    const std::string html = report.html();
    EXPECT_NE(html.find("<caption>Per view</caption>"), std::string::npos);
    EXPECT_NE(html.find("<th>view</th><th class=\"num\">RMSE</th><th class=\"num\">max |d|</th><th>note</th>"), std::string::npos)
        << html;
    EXPECT_NE(html.find("<td>front</td><td class=\"num\">0.031</td><td class=\"num\">1.5 mm</td><td>ok</td>"), std::string::npos);
    EXPECT_NE(html.find("<td class=\"num\">-2e-3</td>"), std::string::npos);
    EXPECT_NE(html.find("<td>&lt;b&gt;</td>"), std::string::npos);  // mixed column: text, escaped
}

TEST(HtmlReport, ShortRowsArePaddedToTheWidestRow) {
    HtmlReport report("ragged");
    report.table({"a", "b"}, {{"1"}, {"2", "3", "4"}});
    EXPECT_EQ(count(report.html(), "<td"), 6u);
}

TEST(HtmlReport, VerdictHeadingAndSvg) {
    HtmlReport report("blocks");
    report.verdict(true, "within tolerance");
    report.verdict(false, "3 views outside");
    report.heading("Details", 3);
    report.svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"/>", "A chart");
    const std::string html = report.html();
    EXPECT_NE(html.find("class=\"verdict pass\""), std::string::npos);
    EXPECT_NE(html.find("<span class=\"word\">FAIL</span>3 views outside"), std::string::npos);
    EXPECT_NE(html.find("<h3>Details</h3>"), std::string::npos);
    EXPECT_NE(html.find("<figure class=\"chart\"><svg"), std::string::npos);
    EXPECT_THROW(report.heading("title again", 1), Error);
}

TEST(HtmlReport, WriteReplacesTheTargetAndLeavesNoTemporary) {
    test::ScratchDir dir;
    const std::string path = dir.file("report.html");
    HtmlReport report("first");
    report.write(path);
    HtmlReport second("second");
    second.write(path);
    EXPECT_EQ(slurp(path), second.html());
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"report.html"}));
}

TEST(HtmlReport, FailedWriteLeavesNoTemporary) {
    test::ScratchDir dir;
    // A directory where the report should go: the page is written completely, then the rename
    // over the directory fails.
    const std::string path = dir.file("report.html");
    std::filesystem::create_directories(path + "/keep");
    try {
        HtmlReport("blocked").write(path);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
    EXPECT_TRUE(std::filesystem::is_directory(path + "/keep"));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"report.html"}));
    EXPECT_THROW(HtmlReport("nowhere").write(dir.file("no/such/dir/report.html")), Error);
}
