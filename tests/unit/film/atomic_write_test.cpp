// A failed write leaves an existing target untouched and no temporary behind.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "film_test_util.h"
#include "voxray/core/error.h"
#include "voxray/film/image_output.h"

using namespace voxray;

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Film small_film(float v) {
    Film film(4, 4, AovSet{});
    for (auto& p : film.rgba) p = Vec4f(v, v, v, 1.f);
    return film;
}

}  // namespace

TEST(AtomicWrite, ReplacesTheTargetAndLeavesNoTemporary) {
    test::ScratchDir dir;
    const std::string path = dir.file("out.png");
    write_image(small_film(0.2f), path, OutputOptions{});
    const std::string first = slurp(path);
    write_image(small_film(0.8f), path, OutputOptions{});
    EXPECT_NE(slurp(path), first);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.png"}));
}

TEST(AtomicWrite, FailedWriteKeepsOldFile) {
    test::ScratchDir dir;
    const std::string path = dir.file("out.png");
    write_image(small_film(0.2f), path, OutputOptions{});
    const std::string before = slurp(path);
    OutputOptions bad;
    bad.png_bits = 12;  // fails inside the writer, after the temporary name is chosen
    try {
        write_image(small_film(0.8f), path, bad);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
    EXPECT_EQ(slurp(path), before);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.png"}));
}

TEST(AtomicWrite, FailedRenameRemovesTheTemporary) {
    test::ScratchDir dir;
    // A non-empty directory where the image should go: the image is written completely, then
    // the rename fails.
    const std::string path = dir.file("out.exr");
    std::filesystem::create_directories(path + "/keep");
    EXPECT_THROW(write_image(small_film(0.5f), path, OutputOptions{}), Error);
    EXPECT_TRUE(std::filesystem::is_directory(path + "/keep"));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.exr"}));
}

TEST(AtomicWrite, MissingDirectoryIsAnError) {
    test::ScratchDir dir;
    const std::string path = dir.file("no/such/dir/out.png");
    try {
        write_image(small_film(0.5f), path, OutputOptions{});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicWrite, ReadOnlyDirectoryKeepsOldFile) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
    test::ScratchDir dir;
    const std::string path = dir.file("out.png");
    write_image(small_film(0.2f), path, OutputOptions{});
    const std::string before = slurp(path);
    ::chmod(dir.path().c_str(), 0500);
    EXPECT_THROW(write_image(small_film(0.8f), path, OutputOptions{}), Error);
    ::chmod(dir.path().c_str(), 0700);
    EXPECT_EQ(slurp(path), before);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.png"}));
}
