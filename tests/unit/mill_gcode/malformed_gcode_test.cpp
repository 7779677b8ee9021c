// Every program in tests/data/malformed-gcode must fail with a voxray::Error whose message holds
// the fragment EXPECTED.tsv gives (file:line:col and what is wrong); with skip_unsupported the
// same message comes back as a warning instead, and nothing throws. None may crash.
#include <gtest/gtest.h>

#include "../corpus_test_util.h"

#include "voxray/core/error.h"
#include "voxray/mill/gcode/gcode.h"

using namespace voxray;
using namespace voxray::mill;

TEST(GcodeMalformed, EachFailsWithItsMessageAndSkipsWithItAsAWarning) {
    const int checked = test::for_each_corpus_entry(
        std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-gcode", ".nc",
        [](const std::string& path, const std::string& name, const std::string& fragment) {
            const std::string expected = name + fragment;
            const std::string message = test::error_message([&] { read_gcode_file(path); });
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
        });
    EXPECT_GE(checked, 15);
}
