// Every file in tests/data/malformed-mill must fail to load with a voxray::Error holding the
// fragment EXPECTED.tsv gives (file:line:col and what is wrong); none may crash.
#include <gtest/gtest.h>

#include "../corpus_test_util.h"

#include "voxray/mill/simulate/mill_job.h"

using namespace voxray;

TEST(MillMalformedScenes, EachFailsWithItsMessage) {
    const int checked = test::for_each_corpus_entry(
        std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-mill", ".toml",
        [](const std::string& file, const std::string& name, const std::string& expected) {
            const std::string message = test::error_message([&] { mill::load_mill_job(file); });
            EXPECT_NE(message.find(expected), std::string::npos) << file << "\n  got: " << message << "\n  want: " << expected;
            EXPECT_NE(message.find(name), std::string::npos) << "the message must name the file: " << message;
        });
    EXPECT_GE(checked, 10);
}
