#include "voxray/core/error.h"

#include <algorithm>

namespace voxray {

std::string SourceLoc::str() const {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (col > 0) s += ":" + std::to_string(col);
    } else if (byte_offset >= 0) {
        s += " (byte " + std::to_string(byte_offset) + ")";
    }
    return s;
}

int edit_distance(std::string_view a, std::string_view b) {
    std::vector<int> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = int(j);
    for (size_t i = 1; i <= a.size(); ++i) {
        int diag = row[0];
        row[0] = int(i);
        for (size_t j = 1; j <= b.size(); ++j) {
            int up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string did_you_mean(std::string_view unknown, const std::vector<std::string>& known) {
    const std::string* best = nullptr;
    int best_d = 1 << 30;
    for (const auto& k : known) {
        const int d = edit_distance(unknown, k);
        const bool prefix = unknown.size() >= 3 && k.compare(0, 3, unknown.substr(0, 3)) == 0;
        if ((d <= 2 || prefix) && d < best_d) {
            best_d = d;
            best = &k;
        }
    }
    return best ? "did you mean '" + *best + "'?" : std::string();
}

}  // namespace voxray
