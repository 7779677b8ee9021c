// HtmlReport: blocks of HTML appended in order, wrapped into one self-contained page.
#include "voxray/report/html_report.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "voxray/core/atomic_file.h"
#include "page_template.h"
#include "voxray/core/error.h"
#include "voxray/report/embed.h"

namespace voxray::report {

namespace {

// A placeholder cell does not decide whether its column is numeric.
bool is_placeholder(std::string_view cell) { return cell.empty() || cell == "-" || cell == "\u2014" || cell == "n/a"; }

// "12", "-0.031", "1.5e-3", "+4 %", "3.2 ms", "inf": a number, optionally followed by a short
// unit. Such columns are right-aligned in monospace so digits line up.
bool reads_as_number(std::string_view cell) {
    size_t i = 0;
    auto digit = [&] { return i < cell.size() && std::isdigit(static_cast<unsigned char>(cell[i])); };
    if (i < cell.size() && (cell[i] == '+' || cell[i] == '-')) ++i;
    else if (cell.substr(0, 3) == "\u2212") i = 3;  // U+2212 minus sign
    if (cell.substr(i) == "inf" || cell.substr(i) == "nan") return true;
    bool digits = false;
    while (digit() || (digits && i < cell.size() && cell[i] == ',')) digits = true, ++i;
    if (i < cell.size() && cell[i] == '.') ++i;
    while (digit()) digits = true, ++i;
    if (!digits) return false;
    if (i + 1 < cell.size() && (cell[i] == 'e' || cell[i] == 'E') &&
        (std::isdigit(static_cast<unsigned char>(cell[i + 1])) || cell[i + 1] == '-' || cell[i + 1] == '+')) {
        i += 2;
        while (digit()) ++i;
    }
    if (i < cell.size() && cell[i] == ' ') ++i;
    const std::string_view unit = cell.substr(i);
    if (unit.size() > 8) return false;
    for (unsigned char c : unit)
        if (!(std::isalpha(c) || c == '%' || c == '/' || c >= 0x80)) return false;  // >= 0x80: µ, °, ² in UTF-8
    return true;
}

std::string figure_of(const std::string& content, const std::string& caption, const std::string& css_class = "") {
    std::string s = css_class.empty() ? "<figure>" : "<figure class=\"" + css_class + "\">";
    s += content;
    if (!caption.empty()) s += "<figcaption>" + html_escape(caption) + "</figcaption>";
    return s + "</figure>\n";
}

// Small renders (a 64x48 test image) would be thumbnails: they are shown enlarged by a whole
// factor, pixelated, so each pixel stays a crisp square and nothing is invented between them.
constexpr int kMinDisplayWidth = 256, kMaxUpscale = 8;

// A PNG cut short still shows in a browser (its first rows) and counts as loaded there, so a
// truncated one is refused here: a complete PNG ends with the 12 bytes of an empty IEND chunk.
void check_ends_with_iend(const std::vector<uint8_t>& png) {
    static constexpr uint8_t iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    if (png.size() < 12 || !std::equal(iend, iend + 12, png.end() - 12))
        throw Error("a report image is a truncated PNG (" + std::to_string(png.size()) + " bytes without the closing IEND chunk)");
}

std::string img_tag(const std::vector<uint8_t>& png, const std::string& alt) {
    if (alt.empty()) throw Error("a report image needs alt text (what it shows)");
    const auto [w, h] = png_dimensions(png);
    check_ends_with_iend(png);
    const int scale = std::clamp(kMinDisplayWidth / std::max(w, 1), 1, kMaxUpscale);
    return "<img src=\"" + png_data_uri(png) + "\" alt=\"" + html_escape(alt) + "\" width=\"" + std::to_string(w * scale) +
           "\" height=\"" + std::to_string(h * scale) + "\"" + (scale > 1 ? " class=\"upscaled\"" : "") + ">";
}

}  // namespace

HtmlReport::HtmlReport(std::string title) : m_title(std::move(title)) {}

void HtmlReport::heading(const std::string& text, int level) {
    if (level < 2 || level > 6) throw Error("report heading level must be 2..6 (1 is the title), got " + std::to_string(level));
    const std::string tag = std::string("h") + std::to_string(level);
    m_body += "<" + tag + ">" + html_escape(text) + "</" + tag + ">\n";
}

void HtmlReport::paragraph(const std::string& text) { m_body += "<p>" + html_escape(text) + "</p>\n"; }

void HtmlReport::paragraph_html(const std::string& html) { m_body += "<p>" + html + "</p>\n"; }

void HtmlReport::verdict(bool pass, const std::string& text) {
    m_body += std::string("<div class=\"verdict ") + (pass ? "pass" : "fail") + "\" role=\"status\"><span class=\"word\">" +
              (pass ? "PASS" : "FAIL") + "</span>" + html_escape(text) + "</div>\n";
}

void HtmlReport::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                       const std::string& caption) {
    size_t columns = header.size();
    for (const auto& row : rows) columns = std::max(columns, row.size());
    std::vector<bool> numeric(columns, false), other(columns, false);
    for (const auto& row : rows)
        for (size_t c = 0; c < row.size(); ++c)
            if (!is_placeholder(row[c])) (reads_as_number(row[c]) ? numeric : other)[c] = true;
    auto cell = [&](const char* tag, size_t c, const std::string& text) {
        const bool num = numeric[c] && !other[c];
        return std::string("<") + tag + (num ? " class=\"num\"" : "") + ">" + html_escape(text) + "</" + tag + ">";
    };

    std::string s = "<table>";
    if (!caption.empty()) s += "<caption>" + html_escape(caption) + "</caption>";
    if (!header.empty()) {
        s += "<thead><tr>";
        for (size_t c = 0; c < header.size(); ++c) s += cell("th", c, header[c]);
        s += "</tr></thead>";
    }
    s += "<tbody>\n";
    for (const auto& row : rows) {
        s += "<tr>";
        for (size_t c = 0; c < columns; ++c) s += cell("td", c, c < row.size() ? row[c] : "");
        s += "</tr>\n";
    }
    m_body += s + "</tbody></table>\n";
}

void HtmlReport::image(const std::vector<uint8_t>& png, const std::string& alt, const std::string& caption) {
    m_body += figure_of(img_tag(png, alt), caption);
}

void HtmlReport::images_row(const std::vector<ReportImage>& images, const std::string& caption) {
    std::string row = "<div class=\"row\">";
    for (const ReportImage& im : images) row += figure_of(img_tag(im.png, im.alt), im.caption);
    m_body += figure_of(row + "</div>", caption, "views");
}

void HtmlReport::svg(const std::string& svg, const std::string& caption) { m_body += figure_of(svg, caption, "chart"); }

std::string HtmlReport::html() const {
    const std::string title = html_escape(m_title);
    std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                    "<meta name=\"generator\" content=\"voxray " VOXRAY_VERSION "\">\n<title>" + title + "</title>\n<style>";
    s += report_detail::page_css();
    s += "</style>\n<script>";
    s += report_detail::page_script();
    s += "</script>\n</head>\n<body data-images-loaded=\"pending\" data-script-errors=\"0\">\n<main>\n<h1>" + title + "</h1>\n";
    s += m_body;
    s += "</main>\n<footer>Written by voxray " VOXRAY_VERSION ". <span id=\"voxray-report-status\">"
         "The image check has not run (scripts disabled?).</span></footer>\n</body>\n</html>\n";
    return s;
}

void HtmlReport::write(const std::string& path) const {
    const std::string page = html();
    write_atomically(path, [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw Error("cannot open " + temp + " for writing: " + std::strerror(errno));
        out.write(page.data(), std::streamsize(page.size()));
        out.close();
        if (!out) throw Error("writing " + temp + " failed: " + std::strerror(errno));
    });
}

}  // namespace voxray::report
