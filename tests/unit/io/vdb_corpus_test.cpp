// The malformed OpenVDB corpus (tests/data/malformed-vdb, written by its make_corpus.py): every
// file fails with a voxray::Error naming the file and containing the fragment EXPECTED.tsv
// gives -- never a crash, an OpenVDB exception or an allocation the file merely claims.
#include <fstream>

#include "io_test_util.h"

namespace voxray {
namespace {

TEST(VdbCorpus, EveryMalformedFileFailsWithAClearError) {
    const std::string dir = std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-vdb";
    std::ifstream in(dir + "/EXPECTED.tsv");
    ASSERT_TRUE(in) << dir;
    std::string line;
    int cases = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const std::string file = line.substr(0, tab), fragment = line.substr(tab + 1);
        SCOPED_TRACE(file);
        VolumeReadOptions o;
        o.memory_cap_bytes = uint64_t(1) << 30;
        std::string message = "(no error)";
        try {
            read_volume(dir + "/" + file, o);
        } catch (const Error& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(file), std::string::npos) << message;
        EXPECT_NE(message.find(fragment), std::string::npos) << message;
        ++cases;
    }
    EXPECT_GE(cases, 10);
}

}  // namespace
}  // namespace voxray
