// The resume part of a path-traced EXR (resume_file.h): written from a ProgressiveState and
// read back into one, bit for bit. Reading checks the part's size and channels against the
// film before allocating, and the scene's fingerprint before anything is used.
#include "voxray/integrator/resume_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdio>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr const char* kVersion = "2";  // 2: the sample count is kept (a last pass can be short)
constexpr int kSumWords = 16;  // two halves x RGBA x (lo, hi)

std::vector<std::string> channel_names(bool adaptive, int aov_words, bool features) {
    std::vector<std::string> names;
    for (const char* half : {"A", "B"})
        for (const char* c : {"R", "G", "B", "A"})
            for (const char* word : {"lo", "hi"}) names.push_back(std::string("sum") + half + "." + c + "." + word);
    if (features)
        for (const char* f : {"albedo", "normal"})
            for (const char* c : {"X", "Y", "Z"})
                for (const char* word : {"lo", "hi"}) names.push_back(std::string("feature.") + f + "." + c + "." + word);
    names.push_back("count.A");
    names.push_back("count.B");
    if (adaptive) {
        names.push_back("active");
        names.push_back("next_sample");
    }
    for (int k = 0; k < aov_words; ++k) names.push_back("aov." + std::to_string(k));
    return names;
}

// A double as two uint32 words (low, high), the bits unchanged: EXR has no 64-bit channels.
void put_double(uint32_t*& w, double x) {
    const uint64_t bits = std::bit_cast<uint64_t>(x);
    *w++ = uint32_t(bits);
    *w++ = uint32_t(bits >> 32);
}

double take_double(const uint32_t*& w) {
    const double x = std::bit_cast<double>(uint64_t(w[0]) | uint64_t(w[1]) << 32);
    w += 2;
    return x;
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace

ExrDataPart resume_part(const ProgressiveState& st, const SceneFingerprint& scene) {
    const size_t pixels = st.halves.pixels();
    const int aov_words = pixels ? int(st.aovs.size() / pixels) : 0;
    ExrDataPart part;
    part.name = kResumePartName;
    const bool features = !st.halves.feature_sums(0).empty() && !st.halves.feature_sums(1).empty();
    part.channels = channel_names(st.adaptive, aov_words, features);
    const size_t per_pixel = part.channels.size();
    part.data.resize(pixels * per_pixel);
    for (size_t i = 0; i < pixels; ++i) {
        uint32_t* w = part.data.data() + i * per_pixel;
        for (int h = 0; h < 2; ++h)
            for (int c = 0; c < 4; ++c) put_double(w, st.halves.sums(h)[i][c]);
        for (int f = 0; features && f < 2; ++f)
            for (int c = 0; c < 3; ++c) put_double(w, st.halves.feature_sums(f)[i][c]);
        *w++ = uint32_t(st.halves.counts(0)[i]);
        *w++ = uint32_t(st.halves.counts(1)[i]);
        if (st.adaptive) {
            *w++ = st.active[i];
            *w++ = uint32_t(st.next_sample[i]);
        }
        for (int k = 0; k < aov_words; ++k) *w++ = st.aovs[i * size_t(aov_words) + size_t(k)];
    }
    part.attributes = {{"voxray:resume_version", kVersion},
                       {"voxray:pass_spp", std::to_string(st.pass_spp)},
                       {"voxray:passes", std::to_string(st.passes)},
                       {"voxray:spp", std::to_string(st.spp)},
                       {"voxray:seconds", number(st.seconds)},
                       {"voxray:adaptive", st.adaptive ? "1" : "0"},
                       {"voxray:noise_target", number(st.noise_target)},
                       {"voxray:scene", fingerprint_json(scene)}};
    return part;
}

std::vector<std::pair<std::string, std::string>> resume_summary(const ProgressiveState& st, double error_estimate,
                                                                bool complete) {
    return {{"voxray:spp", std::to_string(st.spp)},
            {"voxray:passes", std::to_string(st.passes)},
            {"voxray:error_estimate", std::isfinite(error_estimate) ? number(error_estimate) : "unknown"},
            {"voxray:complete", complete ? "yes" : "no (interrupted or a checkpoint: voxray render --resume continues it)"}};
}

ProgressiveState read_resume_state(const std::string& path, const SceneFingerprint& scene, int width, int height,
                                   int aov_words, bool features) {
    auto fail = [&](const std::string& what) -> Error { return Error(path + ": " + what); };
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) throw fail("cannot read it: " + OIIO::geterror());
    int sub = 0;
    while (in->seek_subimage(sub, 0) && in->spec().get_string_attribute("oiio:subimagename") != kResumePartName) ++sub;
    if (!in->seek_subimage(sub, 0))
        throw fail("has no voxray resume state (only EXRs written by voxray's path tracer, render.mode = \"path\", can be continued)");
    const OIIO::ImageSpec spec = in->spec();
    auto attr = [&](const char* key) {
        const std::string v = spec.get_string_attribute(key);
        if (v.empty()) throw fail(std::string("its resume state lacks ") + key);
        return v;
    };
    auto integer = [&](const char* key) {
        const std::string v = attr(key);
        long long x = 0;
        const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
        if (r.ec != std::errc() || r.ptr != v.data() + v.size() || x < 0 || x > (1ll << 31))
            throw fail(std::string("its resume state's ") + key + " is not a count: '" + v + "'");
        return int(x);
    };
    auto real = [&](const char* key) {
        const std::string v = attr(key);
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end != v.c_str() + v.size() || !std::isfinite(x) || x < 0)
            throw fail(std::string("its resume state's ") + key + " is not a number: '" + v + "'");
        return x;
    };
    if (attr("voxray:resume_version") != kVersion)
        throw fail("its resume state has version " + attr("voxray:resume_version") + "; this voxray reads " + kVersion);
    SceneFingerprint stored;
    try {
        stored = fingerprint_from_json(attr("voxray:scene"));
    } catch (const Error& e) {
        throw fail(e.what());
    }
    const std::string differs = fingerprint_differences(stored, scene);
    if (!differs.empty()) throw fail("was rendered from another scene: " + differs);
    if (spec.width != width || spec.height != height)
        throw fail("its resume state is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", the render " +
                   std::to_string(width) + "x" + std::to_string(height));
    ProgressiveState st;
    st.width = width;
    st.height = height;
    st.pass_spp = integer("voxray:pass_spp");
    st.passes = integer("voxray:passes");
    st.spp = integer("voxray:spp");
    st.seconds = real("voxray:seconds");
    st.adaptive = attr("voxray:adaptive") == "1";
    st.noise_target = real("voxray:noise_target");
    if (st.pass_spp < 1) throw fail("its resume state's pass size is 0");
    // Passes take pass_spp samples, the last one possibly fewer.
    if (st.spp > int64_t(st.passes) * st.pass_spp || st.spp <= (int64_t(st.passes) - 1) * st.pass_spp)
        throw fail("its resume state's sample count " + std::to_string(st.spp) + " does not fit its " +
                   std::to_string(st.passes) + " passes");
    // EXR keeps channels sorted by name: find each one the state needs.
    const std::vector<std::string> names = channel_names(st.adaptive, aov_words, features);
    std::vector<size_t> where;
    for (const std::string& n : names) {
        const auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), n);
        if (it == spec.channelnames.end() || spec.nchannels != int(names.size()))
            throw fail("its resume state has " + std::to_string(spec.nchannels) + " channels, not the " +
                       std::to_string(names.size()) + " this render keeps (other AOVs: it was written for another output kind)");
        where.push_back(size_t(it - spec.channelnames.begin()));
    }
    const size_t pixels = size_t(width) * size_t(height), per_pixel = names.size();
    std::vector<uint32_t> file_order(pixels * per_pixel), words(pixels * per_pixel);
    if (!in->read_image(sub, 0, 0, int(per_pixel), OIIO::TypeDesc::UINT32, file_order.data()))
        throw fail("cannot read its resume state (truncated?): " + in->geterror());
    for (size_t i = 0; i < pixels; ++i)
        for (size_t c = 0; c < per_pixel; ++c) words[i * per_pixel + c] = file_order[i * per_pixel + where[c]];
    st.halves = HalfBuffers(width, height);
    if (features)
        for (int f = 0; f < 2; ++f) st.halves.feature_sums(f).assign(pixels, glm::dvec3(0.0));
    if (st.adaptive) {
        st.active.resize(pixels);
        st.next_sample.resize(pixels);
    }
    st.aovs.resize(pixels * size_t(aov_words));
    for (size_t i = 0; i < pixels; ++i) {
        const uint32_t* w = words.data() + i * per_pixel;
        for (int h = 0; h < 2; ++h)
            for (int c = 0; c < 4; ++c) st.halves.sums(h)[i][c] = take_double(w);
        for (int f = 0; features && f < 2; ++f)
            for (int c = 0; c < 3; ++c) st.halves.feature_sums(f)[i][c] = take_double(w);
        st.halves.counts(0)[i] = int(*w++);
        st.halves.counts(1)[i] = int(*w++);
        if (st.adaptive) {
            st.active[i] = uint8_t(*w++ != 0);
            st.next_sample[i] = int(*w++);
        }
        for (int k = 0; k < aov_words; ++k) st.aovs[i * size_t(aov_words) + size_t(k)] = *w++;
    }
    return st;
}

}  // namespace voxray
