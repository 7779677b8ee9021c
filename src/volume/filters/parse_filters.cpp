// The [[volume]] `filters` key: an ordered list of manipulation-stage filters.
#include "voxray/volume/filters/volume_filters.h"

namespace voxray {

const std::vector<std::string>& filter_keys() {
    static const std::vector<std::string> keys{"filters"};
    return keys;
}

std::vector<FilterDesc> parse_filters(scene::TableReader& r) {
    std::vector<FilterDesc> out;
    const toml::array* arr = r.array("filters");
    if (!arr) return out;
    int i = 0;
    for (const toml::node& n : *arr) {
        const std::string where = "filter " + std::to_string(++i);
        const toml::table* t = n.as_table();
        if (!t)
            throw Error(scene::loc_of(n, r.file()),
                        where + ": expected a table, e.g. {type = \"median\", radius = 1} or {type = \"gaussian\", sigma = 1.5}");
        // The type decides which keys the table may hold.
        const auto type = scene::TableReader(*t, r.file(), where, {}).choice("type", {"median", "gaussian"});
        if (!type) throw Error(scene::loc_of(n, r.file()), where + ": type is required: \"median\" or \"gaussian\"");
        FilterDesc f;
        if (*type == "median") {
            scene::TableReader p(*t, r.file(), where + " (median)", {"type", "radius"});
            f.kind = FilterDesc::Kind::median;
            f.radius = int(p.integer("radius", 1, 2).value_or(1));
            p.finish();
        } else {
            scene::TableReader p(*t, r.file(), where + " (gaussian)", {"type", "sigma"});
            f.kind = FilterDesc::Kind::gaussian;
            f.sigma = p.number("sigma", 0.1, 16.0).value_or(1.0);
            p.finish();
        }
        out.push_back(f);
    }
    return out;
}

}  // namespace voxray
