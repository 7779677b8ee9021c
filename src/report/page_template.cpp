#include "page_template.h"

namespace voxray::report_detail {

std::string_view page_css() {
    return R"css(
:root { color-scheme: light; }
body { margin: 0; background: #fff; color: #1b1b1b;
  font: 15px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; }
main, footer { max-width: 1100px; margin: 0 auto; padding: 20px 28px; }
h1 { font-size: 1.7em; margin: 0 0 .4em; }
h2 { font-size: 1.3em; margin: 1.6em 0 .5em; border-bottom: 1px solid #ddd; padding-bottom: .2em; }
h3, h4, h5, h6 { font-size: 1.05em; margin: 1.2em 0 .4em; }
p { max-width: 75ch; }
code, .num { font-family: ui-monospace, "DejaVu Sans Mono", Menlo, Consolas, monospace; font-variant-numeric: tabular-nums; }
.verdict { font-size: 1.5em; font-weight: 700; margin: .8em 0; padding: .45em .8em; border: 2px solid; border-radius: 6px; }
.verdict .word { letter-spacing: .08em; margin-right: .6em; }
.verdict.pass { background: #e6f4ea; color: #0b5d1e; border-color: #0b5d1e; }
.verdict.fail { background: #fdecea; color: #8a1c14; border-color: #8a1c14; }
table { border-collapse: collapse; margin: 1em 0; font-size: .95em; }
caption { caption-side: top; text-align: left; font-weight: 600; padding-bottom: .3em; }
th, td { padding: .25em .75em; border-bottom: 1px solid #e2e2e2; text-align: left; vertical-align: top; }
th { background: #f3f3f3; border-bottom: 2px solid #bbb; }
th.num, td.num { text-align: right; white-space: nowrap; }
th.num { font-family: inherit; }
tbody tr:nth-child(even) { background: #fafafa; }
figure { margin: 1em 0; }
figcaption { font-size: .9em; color: #444; margin-top: .3em; max-width: 75ch; }
/* Transparent pixels show as a checkerboard, not as page white. */
figure img { display: block; max-width: 100%; height: auto; border: 1px solid #ccc;
  background: repeating-conic-gradient(#ddd 0 25%, #fff 0 50%) 0 0 / 16px 16px; }
img.upscaled { image-rendering: pixelated; }
.row { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.row figure { margin: 0; }
svg { max-width: 100%; height: auto; }
footer { color: #555; font-size: .85em; border-top: 1px solid #ddd; }
@media print {
  body { font-size: 10.5pt; }
  main, footer { max-width: none; padding: 0; }
  .verdict, th, tbody tr, figure img { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
  figure, table, .verdict { break-inside: avoid; }
  h2, h3, h4 { break-after: avoid; }
}
)css";
}

std::string_view page_script() {
    // In <head>, so it counts errors of every later script. Resource load errors (a broken
    // image) reach the capturing listener as plain Events; only ErrorEvents are script errors.
    return R"js(
(function () {
  var errors = 0;
  function mark() { if (document.body) document.body.setAttribute('data-script-errors', String(errors)); }
  window.addEventListener('error', function (e) { if (e instanceof ErrorEvent) { errors++; mark(); } }, true);
  window.addEventListener('unhandledrejection', function () { errors++; mark(); });
  window.addEventListener('load', function () {
    var images = document.images, ok = 0;
    for (var i = 0; i < images.length; i++) if (images[i].complete && images[i].naturalWidth > 0) ok++;
    document.body.setAttribute('data-images-loaded', ok + '/' + images.length);
    mark();
    var status = document.getElementById('voxray-report-status');
    if (status) status.textContent = (ok === images.length ? 'All ' : 'Only ') + ok + ' of ' + images.length +
      ' images loaded' + (errors ? '; ' + errors + ' script error(s)' : '') + '.';
  });
})();
)js";
}

}  // namespace voxray::report_detail
