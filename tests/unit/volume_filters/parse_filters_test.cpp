// The [[volume]] `filters` key.
#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/volume/filters/volume_filters.h"

using namespace voxray;

namespace {

std::vector<FilterDesc> parse(const std::string& text) {
    toml::table t = toml::parse(std::string_view(text), std::string_view("scene.toml"));
    scene::TableReader r(t, "scene.toml", "[[volume]] #1", filter_keys());
    auto out = parse_filters(r);
    r.finish();
    return out;
}

std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ParseFilters, ReadsTheListInOrder) {
    auto f = parse(R"(filters = [{type = "median", radius = 2}, {type = "gaussian", sigma = 1.5}, {type = "median"}])");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].kind, FilterDesc::Kind::median);
    EXPECT_EQ(f[0].radius, 2);
    EXPECT_EQ(f[1].kind, FilterDesc::Kind::gaussian);
    EXPECT_DOUBLE_EQ(f[1].sigma, 1.5);
    EXPECT_EQ(f[2].radius, 1);  // default radius
    EXPECT_TRUE(parse("").empty());
    EXPECT_EQ(filter_keys(), std::vector<std::string>{"filters"});
}

TEST(ParseFilters, ErrorsNameTheFilterAndItsKeys) {
    std::string e = error_of(R"(filters = [{type = "medain"}])");
    EXPECT_NE(e.find("did you mean 'median'"), std::string::npos) << e;
    e = error_of(R"(filters = [{type = "median", radius = 3}])");
    EXPECT_NE(e.find("radius"), std::string::npos) << e;
    e = error_of(R"(filters = [{type = "median", sigma = 1}])");  // a Gaussian key on a median
    EXPECT_NE(e.find("unknown key 'sigma'"), std::string::npos) << e;
    e = error_of(R"(filters = [{type = "gaussian", sigma = 0}])");
    EXPECT_NE(e.find("sigma"), std::string::npos) << e;
    e = error_of(R"(filters = [{radius = 1}])");
    EXPECT_NE(e.find("type is required"), std::string::npos) << e;
    e = error_of(R"(filters = ["median"])");
    EXPECT_NE(e.find("expected a table"), std::string::npos) << e;
    EXPECT_NE(e.find("scene.toml:1"), std::string::npos) << e;
}
