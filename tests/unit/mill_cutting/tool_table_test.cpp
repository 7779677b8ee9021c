// Tool tables: a complete one, defaults, tools inside a scene, and every file of
// tests/data/malformed-tools failing with the message EXPECTED.tsv gives.
#include <gtest/gtest.h>

#include "../corpus_test_util.h"

#include "voxray/mill/cutting/tool_table.h"

using namespace voxray;
using namespace voxray::mill;

namespace {
ToolTable parse(const std::string& text) { return parse_tool_table(toml::parse(text, std::string_view("t.toml")), "t.toml"); }
}  // namespace

TEST(MillToolTable, ReadsEveryKeyAndDefaults) {
    const ToolTable table = parse(R"(
        [camera]            # a scene's other tables are not the tool table's business
        fov = 30
        [[tool]]
        number = 7
        name = "rougher"
        type = "bull"
        diameter = 10
        corner_radius = 1.5
        flute_length = 22
        shank_diameter = 12
        shank_length = 40
        holder_diameter = 50
        holder_length = 60
        [[tool]]
        number = 2
        type = "ball"
        diameter = 6
        flute_length = 12
        shank_length = 30
    )");
    ASSERT_EQ(table.tools.size(), 2u);
    const Tool& a = table.tools[0];
    EXPECT_EQ(a.number, 7);
    EXPECT_EQ(a.name, "rougher");
    EXPECT_EQ(a.type, ToolType::bull);
    EXPECT_DOUBLE_EQ(a.diameter, 10);
    EXPECT_DOUBLE_EQ(a.corner_radius, 1.5);
    EXPECT_DOUBLE_EQ(a.flute_length, 22);
    EXPECT_DOUBLE_EQ(a.shank_diameter, 12);
    EXPECT_DOUBLE_EQ(a.shank_length, 40);
    EXPECT_DOUBLE_EQ(a.holder_diameter, 50);
    EXPECT_DOUBLE_EQ(a.holder_length, 60);
    EXPECT_EQ(a.loc.line, 4);
    const Tool* b = table.find(2);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->name, "T2");
    EXPECT_DOUBLE_EQ(b->corner_radius, 3.0);   // a ball's is D/2
    EXPECT_DOUBLE_EQ(b->shank_diameter, 6.0);  // default: the diameter
    EXPECT_FALSE(b->has_holder());
    EXPECT_EQ(table.find(3), nullptr);
    EXPECT_TRUE(parse("[camera]\nfov = 30\n").tools.empty());
}

TEST(MillToolTable, MalformedTablesFailWithTheirMessage) {
    const int checked = test::for_each_corpus_entry(
        std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-tools", ".toml",
        [](const std::string& path, const std::string& name, const std::string& expected) {
            const std::string message = test::error_message([&] { read_tool_table_file(path); });
            EXPECT_NE(message.find(expected), std::string::npos) << name << "\n  got: " << message << "\n  want: " << expected;
            EXPECT_NE(message.find(name), std::string::npos) << "the message must name the file: " << message;
        });
    EXPECT_GE(checked, 20);
}

TEST(MillToolTable, MissingFileIsAnError) {
    EXPECT_THROW(read_tool_table_file("/nonexistent/tools.toml"), Error);
}
