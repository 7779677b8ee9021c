// Every file in tests/data/malformed-mill must fail to load with a voxray::Error holding the
// fragment EXPECTED.tsv gives (file:line:col and what is wrong); none may crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "voxray/mill/simulate/mill_job.h"

using namespace voxray;

TEST(MillMalformedScenes, EachFailsWithItsMessage) {
    const std::string dir = std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-mill";
    std::ifstream table(dir + "/EXPECTED.tsv");
    ASSERT_TRUE(table) << "missing " << dir << "/EXPECTED.tsv";
    std::string line;
    int checked = 0;
    while (std::getline(table, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const std::string file = dir + "/" + line.substr(0, tab), expected = line.substr(tab + 1);
        std::string message = "(no error)";
        try {
            mill::load_mill_job(file);
        } catch (const Error& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(expected), std::string::npos) << file << "\n  got: " << message << "\n  want: " << expected;
        EXPECT_NE(message.find(line.substr(0, tab)), std::string::npos) << "the message must name the file: " << message;
        ++checked;
    }
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().extension() == ".toml";
    EXPECT_EQ(files, checked);
    EXPECT_GE(checked, 10);
}
