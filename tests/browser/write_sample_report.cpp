// Writes a sample report for the browser test: a render of the built-in scene in two views, a
// histogram, a colour legend and a table, the blocks compare's report is made of.
//   voxray_sample_report OUT.html [good|broken-image|truncated-image|script-error|console-error]
// The broken variants add one defect each; scripts/check-report-in-browser.sh must catch it.
#include <cstdio>
#include <string>

#include "voxray/core/error.h"
#include "voxray/integrator/render.h"
#include "voxray/report/embed.h"
#include "voxray/report/html_report.h"
#include "voxray/report/svg_charts.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

Film render_default_scene() {
    // A 64-pixel image needs no 160^3 phantom; 64^3 generates in a tenth of the time.
    const SceneDesc desc =
        parse_scene(default_scene_text(), "<default scene>", {"film.width=64", "film.height=48", "volume.phantom.dims=64"});
    const RenderScene scene = build_scene(desc);
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions options;
    options.threads = 1;  // a test beside others on a small machine
    options.quiet = true;
    render(scene, film, options);
    return film;
}

report::HtmlReport sample_report() {
    report::HtmlReport page("Sample report: the default scene");
    page.verdict(true, "every view within tolerance (sample data)");
    page.paragraph("A render of the built-in scene, a deviation histogram and a table, "
                   "as compare writes them. Text with <markup> & quotes \"stays\" text.");
    page.heading("Views");
    const Film film = render_default_scene();
    OutputOptions raw;
    raw.view = "Raw";
    page.images_row({{report::encode_png(film), "the default scene, sRGB Standard view", "sRGB, Standard"},
                     {report::encode_png(film, raw), "the default scene, Raw view (linear values as display code)", "sRGB, Raw"}},
                    "The default scene at 64\u00d748, through two OCIO views.");

    page.heading("Deviation");
    report::HistogramChart chart;
    chart.edges = {-0.5, -0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
    chart.counts = {1, 3, 8, 20, 45, 50, 22, 9, 2, 0};
    chart.band = std::make_pair(-0.2, 0.2);
    chart.title = "Signed deviation";
    chart.x_label = "deviation (mm)";
    chart.y_label = "area (mm\u00b2)";
    chart.bin_colours = {"#2166ac", "#4393c3", "#92c5de", "#d1e5f0", "#f7f7f7",
                         "#f7f7f7", "#fddbc7", "#f4a582", "#d6604d", "#b2182b"};
    page.svg(report::svg_histogram(chart), "Deviation histogram; the shaded band is the tolerance.");
    report::ColourLegend legend;
    legend.stops = {{-0.5, "#2166ac"}, {0.0, "#f7f7f7"}, {0.5, "#b2182b"}};
    legend.units = "mm";
    legend.band = std::make_pair(-0.2, 0.2);
    legend.band_colour = "rgba(0,0,0,0.15)";
    page.svg(report::svg_colour_legend(legend), "Colour scale of the deviation images.");

    page.heading("Per view");
    page.table({"view", "RMSE", "max |d|", "within band", "note"},
               {{"front left", "0.031", "0.42 mm", "97.5 %", "ok"},
                {"front right", "0.029", "0.38 mm", "98.1 %", "ok"},
                {"top", "0.112", "1.20 mm", "81.0 %", "outside"}},
               "Sample figures.");
    return page;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: %s OUT.html [good|broken-image|truncated-image|script-error|console-error]\n", argv[0]);
        return 2;
    }
    const std::string variant = argc == 3 ? argv[2] : "good";
    try {
        report::HtmlReport page = sample_report();
        if (variant == "broken-image")
            page.paragraph_html("<img src=\"data:image/png;base64,@@not-base64@@\" alt=\"broken on purpose\" width=\"64\" height=\"48\">");
        else if (variant == "truncated-image") {
            // HtmlReport::image refuses a truncated PNG, so it is written by hand: what the
            // browser shows as loaded and only the checker's PNG walk catches.
            std::vector<uint8_t> png = report::encode_png(render_default_scene());
            png.resize(png.size() / 2);
            page.paragraph_html("<img src=\"" + report::png_data_uri(png) + "\" alt=\"half a PNG on purpose\" width=\"64\" height=\"48\">");
        } else if (variant == "script-error")
            page.paragraph_html("<script>voxray_no_such_function();</script>");
        else if (variant == "console-error")
            page.paragraph_html("<script>console.error('voxray: a deliberate console error');</script>");
        else if (variant != "good")
            throw Error("unknown variant '" + variant + "'; use good, broken-image, truncated-image, script-error or console-error");
        page.write(argv[1]);
    } catch (const Error& e) {
        std::fprintf(stderr, "voxray_sample_report: %s\n", e.what());
        return 1;
    }
    return 0;
}
