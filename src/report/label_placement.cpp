#include "label_placement.h"

namespace voxray::report_detail {

double text_width(const std::string& text) {
    int chars = 0;
    for (unsigned char c : text) chars += (c & 0xC0) != 0x80;
    return 0.6 * 11.0 * chars;
}

std::optional<PlacedLabel> place_label(const std::string& text, double x, double y, const report::ChartRect& frame,
                                       const std::vector<report::ChartRect>& markers,
                                       const std::vector<report::ChartRect>& labels) {
    const double w = text_width(text), h = kLabelHeight, gap = 9.0;
    // The box's top-left for each candidate (the text is start-anchored at its left edge).
    struct Candidate {
        double x0, y0;
    };
    const Candidate candidates[] = {
        {x + gap, y - h / 2},          {x - gap - w, y - h / 2},   // right, left
        {x - w / 2, y - gap - h},      {x - w / 2, y + gap},       // above, below
        {x + gap * 0.7, y - gap * 0.7 - h}, {x + gap * 0.7, y + gap * 0.7},
        {x - gap * 0.7 - w, y - gap * 0.7 - h}, {x - gap * 0.7 - w, y + gap * 0.7},
    };
    for (const Candidate& c : candidates) {
        const report::ChartRect box{c.x0, c.y0, c.x0 + w, c.y0 + h};
        if (!box.inside(frame)) continue;
        bool free = true;
        for (const report::ChartRect& m : markers) free = free && !box.overlaps(m);
        for (const report::ChartRect& l : labels) free = free && !box.overlaps(l);
        if (!free) continue;
        // The baseline sits at the descent above the box's bottom (about a fifth of its height).
        return PlacedLabel{c.x0, c.y0 + h - 2.5, box};
    }
    return std::nullopt;
}

}  // namespace voxray::report_detail
