// Every program in tests/data/malformed-gcode must fail with a voxray::Error whose message holds
// the fragment EXPECTED.tsv gives (file:line:col and what is wrong); with skip_unsupported the
// same message comes back as a warning instead, and nothing throws. None may crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "voxray/core/error.h"
#include "voxray/mill/gcode/gcode.h"

using namespace voxray;
using namespace voxray::mill;

TEST(GcodeMalformed, EachFailsWithItsMessageAndSkipsWithItAsAWarning) {
    const std::string dir = std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-gcode";
    std::ifstream table(dir + "/EXPECTED.tsv");
    ASSERT_TRUE(table) << "missing " << dir << "/EXPECTED.tsv";
    std::string line;
    int checked = 0;
    while (std::getline(table, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const std::string name = line.substr(0, tab), path = dir + "/" + name, expected = name + line.substr(tab + 1);
        std::string message = "(no error)";
        try {
            read_gcode_file(path);
        } catch (const Error& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(expected), std::string::npos) << path << "\n  got: " << message << "\n  want: " << expected;
        GcodeOptions skip;
        skip.skip_unsupported = true;
        std::string warning = "(no warning)";
        try {
            const GcodeProgram p = read_gcode_file(path, skip);
            if (!p.warnings.empty()) warning = p.warnings[0];
        } catch (const Error& e) {
            warning = std::string("threw: ") + e.what();
        }
        EXPECT_NE(warning.find(expected), std::string::npos) << path << "\n  got: " << warning << "\n  want: " << expected;
        ++checked;
    }
    EXPECT_GE(checked, 15);
    int files = 0;  // every program in the folder is listed
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().extension() == ".nc";
    EXPECT_EQ(files, checked);
}
