// The malformed-file corpus (tests/data/malformed, written by make_corpus.py): every file must
// fail with a voxray::Error whose message contains the fragment EXPECTED.tsv gives, and never
// crash, hang or allocate what the header merely claims.
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "io_test_util.h"

namespace voxray {
namespace {

struct MalformedCase {
    std::string file;
    std::string fragment;
    friend void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.file; }
};

std::string corpus_dir() { return std::string(VOXRAY_TEST_DATA_DIR) + "/malformed"; }

std::vector<MalformedCase> load_expected() {
    std::vector<MalformedCase> out;
    std::ifstream in(corpus_dir() + "/EXPECTED.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        size_t tab = line.find('\t');
        if (tab == std::string::npos) continue;
        out.push_back({line.substr(0, tab), line.substr(tab + 1)});
    }
    return out;
}

class MalformedCorpus : public testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedCorpus, FailsWithAClearError) {
    const MalformedCase& c = GetParam();
    const std::string path = corpus_dir() + "/" + c.file;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    VolumeReadOptions options;
    options.memory_cap_bytes = uint64_t(1) << 30;  // a header may claim more, never get it
    std::string message;
    try {
        read_volume(path, options);
        FAIL() << c.file << " was read without an error";
    } catch (const Error& e) {
        message = e.what();
    }
    EXPECT_NE(message.find(c.fragment), std::string::npos)
        << "file: " << c.file << "\nexpected fragment: " << c.fragment << "\nmessage: " << message;
    // Errors name the file they are about (or the data file it points at).
    EXPECT_NE(message.find(corpus_dir()), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedCorpus, testing::ValuesIn(load_expected()),
                         [](const testing::TestParamInfo<MalformedCase>& info) {
                             std::string name = info.param.file;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

TEST(MalformedCorpusTable, HasEnoughCasesAndEveryFileIsListed) {
    auto cases = load_expected();
    EXPECT_GE(cases.size(), 25u);
    std::set<std::string> listed;
    for (const auto& c : cases) listed.insert(c.file);
    for (const auto& e : std::filesystem::directory_iterator(corpus_dir())) {
        std::string name = e.path().filename().string();
        if (name == "EXPECTED.tsv" || name == "make_corpus.py") continue;
        EXPECT_TRUE(listed.count(name)) << name << " is in the corpus but not in EXPECTED.tsv";
    }
}

TEST(MalformedHeader, OversizedHeaderIsRefused) {
    test::TempDir dir;
    std::string p = dir.file("big.nrrd");
    test::write_file(p, "NRRD0004\n# " + std::string(size_t(1) << 21, 'x') + "\n");
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "header line longer than", test::error_of([&] { read_volume(p); }));
    test::write_file(p, "ObjectType = Image\n" + std::string(size_t(1) << 21, 'x'));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "longer than", test::error_of([&] { read_volume(dir.file("big.nrrd")); }));
}

}  // namespace
}  // namespace voxray
