// The malformed-file corpora (tests/data/malformed and tests/data/malformed-dicom, each written
// by its make_corpus.py): every file must fail with a voxray::Error whose message contains the
// fragment EXPECTED.tsv gives, and never crash, hang or allocate what the header merely claims.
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
    std::string dir;
    friend void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.file; }
};

std::string corpus_dir(const char* name = "malformed") { return std::string(VOXRAY_TEST_DATA_DIR) + "/" + name; }

std::vector<MalformedCase> load_expected(const char* name = "malformed") {
    std::vector<MalformedCase> out;
    std::ifstream in(corpus_dir(name) + "/EXPECTED.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        size_t tab = line.find('\t');
        if (tab == std::string::npos) continue;
        out.push_back({line.substr(0, tab), line.substr(tab + 1), corpus_dir(name)});
    }
    return out;
}

class MalformedCorpus : public testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedCorpus, FailsWithAClearError) {
    const MalformedCase& c = GetParam();
    const std::string path = c.dir + "/" + c.file;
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
    EXPECT_NE(message.find(c.dir), std::string::npos) << message;
}

std::string case_name(const testing::TestParamInfo<MalformedCase>& info) {
    std::string name = info.param.file;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedCorpus, testing::ValuesIn(load_expected()), case_name);
INSTANTIATE_TEST_SUITE_P(Dicom, MalformedCorpus, testing::ValuesIn(load_expected("malformed-dicom")), case_name);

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
    std::set<std::string> dicom;
    for (const auto& c : load_expected("malformed-dicom")) dicom.insert(c.file);
    EXPECT_GE(dicom.size(), 15u);
    for (const auto& e : std::filesystem::directory_iterator(corpus_dir("malformed-dicom"))) {
        std::string name = e.path().filename().string();
        if (name == "EXPECTED.tsv" || name == "make_corpus.py" || !e.is_regular_file()) continue;
        EXPECT_TRUE(dicom.count(name)) << name << " is in the DICOM corpus but not in its EXPECTED.tsv";
        EXPECT_LT(std::filesystem::file_size(e.path()), 20000u) << name;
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
