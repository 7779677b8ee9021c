// Every file in tests/data/malformed-scenes must fail with a voxray::Error whose message holds
// the fragment EXPECTED.tsv gives (file:line:col and what is wrong); none may crash.
#include <gtest/gtest.h>

#include "../corpus_test_util.h"

#include "voxray/scene/render_scene.h"

using namespace voxray;

TEST(MalformedScenes, EachFailsWithItsMessage) {
    const int checked = test::for_each_corpus_entry(
        std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-scenes", ".toml",
        [](const std::string& file, const std::string& name, const std::string& expected) {
            // build_scene too: some errors (several volumes) are found there, before any load.
            const std::string message = test::error_message([&] { build_scene(load_scene_file(file)); });
            EXPECT_NE(message.find(expected), std::string::npos) << file << "\n  got: " << message << "\n  want: " << expected;
            EXPECT_NE(message.find(name), std::string::npos) << "the message must name the file: " << message;
        });
    EXPECT_GE(checked, 20);
}
