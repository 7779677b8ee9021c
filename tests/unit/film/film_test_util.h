// Shared helpers for the film tests: a scratch directory, a scoped $OCIO and an OIIO reader.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

namespace voxray::test {

// A fresh directory under the system temp dir, removed with its contents at scope end.
class ScratchDir {
public:
    ScratchDir() {
        std::random_device rd;
        m_path = std::filesystem::temp_directory_path() / ("voxray-film-test-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    std::string file(const std::string& name) const { return (m_path / name).string(); }
    const std::filesystem::path& path() const { return m_path; }
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(m_path)) out.push_back(e.path().filename().string());
        return out;
    }

private:
    std::filesystem::path m_path;
};

// Sets $OCIO for one scope, restoring the previous value.
class ScopedOcioEnv {
public:
    explicit ScopedOcioEnv(const std::string& value) {
        if (const char* old = std::getenv("OCIO")) m_old = old, m_had = true;
        ::setenv("OCIO", value.c_str(), 1);
    }
    ~ScopedOcioEnv() {
        if (m_had) ::setenv("OCIO", m_old.c_str(), 1);
        else ::unsetenv("OCIO");
    }
    ScopedOcioEnv(const ScopedOcioEnv&) = delete;
    ScopedOcioEnv& operator=(const ScopedOcioEnv&) = delete;

private:
    std::string m_old;
    bool m_had = false;
};

// Reads all channels as `type`; fills spec. Straight alpha is kept as stored (no OIIO
// re-association), so tests see the file's bytes.
template <class T>
std::vector<T> read_pixels(const std::string& path, OIIO::TypeDesc type, OIIO::ImageSpec& spec) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    spec = in->spec();
    std::vector<T> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, type, px.data())) << in->geterror();
    in->close();
    return px;
}

}  // namespace voxray::test
