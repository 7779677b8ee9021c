// One self-contained HTML report file: CSS inline, images as base64 PNG, charts as inline SVG,
// no network. A tiny inline script checks on load that every image decoded and writes the
// result into the DOM (<body data-images-loaded="N/M" data-script-errors="K"> and a footer
// line), so a headless browser's --dump-dom can verify the page (scripts/check-report-in-browser.sh).
// Blocks appear in the order they are added.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace voxray::report {

struct ReportImage {
    std::vector<uint8_t> png;  // from encode_png
    std::string alt;           // required: what the image shows
    std::string caption;       // shown under it; may be empty
};

class HtmlReport {
public:
    explicit HtmlReport(std::string title);

    void heading(const std::string& text, int level = 2);  // level 2..6 (the title is h1)
    void paragraph(const std::string& text);               // escaped
    void paragraph_html(const std::string& html);          // trusted markup; the caller escapes
    void verdict(bool pass, const std::string& text);      // big PASS / FAIL banner
    // Cells are text (escaped). A column whose cells all read as numbers ("0.031", "-2e-3",
    // "97.5 %"; "-", "n/a" and empty cells aside) is right-aligned in monospace.
    void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
               const std::string& caption = "");
    // <img> with alt and explicit width/height: the PNG's own, or a whole multiple of it (at
    // most 8x, pixelated) for images under 256 pixels wide. Throws voxray::Error if png is not
    // a complete PNG (signature, IHDR, closing IEND) or alt is empty.
    void image(const std::vector<uint8_t>& png, const std::string& alt, const std::string& caption = "");
    void image(const ReportImage& image) { this->image(image.png, image.alt, image.caption); }
    // Several images side by side (e.g. views), each with its caption; wraps on narrow pages.
    void images_row(const std::vector<ReportImage>& images, const std::string& caption = "");
    void svg(const std::string& svg, const std::string& caption = "");  // from svg_charts.h

    std::string html() const;
    // Temp file beside `path`, renamed over it when complete; throws voxray::Error naming the
    // path, and never leaves a half-written report or a temporary behind.
    void write(const std::string& path) const;

private:
    std::string m_title;
    std::string m_body;  // the blocks, already HTML
};

}  // namespace voxray::report
