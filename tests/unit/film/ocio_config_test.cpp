// The embedded OCIO config: it loads, validates, has the spaces/displays/views we promise,
// and $OCIO replaces it.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <OpenColorIO/OpenColorIO.h>
#include <gtest/gtest.h>

#include "film_test_util.h"
#include "voxray/core/error.h"
#include "voxray/film/image_output.h"

namespace OCIO = OCIO_NAMESPACE;
using namespace voxray;
using voxray::test::ScopedOcioEnv;

namespace {

OCIO::ConstConfigRcPtr embedded() {
    std::istringstream in{std::string(builtin_ocio_config())};
    return OCIO::Config::CreateFromStream(in);
}


}  // namespace

TEST(OcioConfig, EmbeddedConfigValidates) {
    OCIO::ConstConfigRcPtr config;
    ASSERT_NO_THROW(config = embedded());
    EXPECT_NO_THROW(config->validate());
}

TEST(OcioConfig, HasPromisedSpacesDisplaysAndViews) {
    auto config = embedded();
    for (const char* cs : {"Linear Rec.709 (sRGB)", "ACEScg", "ACES2065-1", "CIE XYZ-D65", "Linear Rec.2020", "Raw"})
        EXPECT_TRUE(config->getColorSpace(cs)) << cs;
    EXPECT_STREQ(config->getColorSpace(OCIO::ROLE_SCENE_LINEAR)->getName(), "Linear Rec.709 (sRGB)");
    ::unsetenv("OCIO");
    EXPECT_EQ(list_displays(), (std::vector<std::string>{"sRGB", "Rec.709"}));
    for (const char* d : {"sRGB", "Rec.709"})
        EXPECT_EQ(list_views(d), (std::vector<std::string>{"Standard", "ACES 1.0 - SDR Video", "Raw"})) << d;
    EXPECT_EQ(active_ocio_config_source(), "built-in");
}

TEST(OcioConfig, WhiteMapsToD65InXyz) {
    auto cpu = embedded()->getProcessor("scene_linear", "CIE XYZ-D65")->getDefaultCPUProcessor();
    float white[3] = {1.f, 1.f, 1.f};
    cpu->applyRGB(white);
    // D65 as the Rec.709 standard gives it, xy = (0.3127, 0.3290), with Y = 1.
    const double x = 0.3127, y = 0.3290;
    EXPECT_NEAR(white[0], x / y, 1e-5);
    EXPECT_NEAR(white[1], 1.0, 1e-5);
    EXPECT_NEAR(white[2], (1.0 - x - y) / y, 1e-5);
}

TEST(OcioConfig, WorkingSpacesRoundTrip) {
    auto config = embedded();
    for (const char* cs : {"ACEScg", "ACES2065-1", "CIE XYZ-D65", "Linear Rec.2020"}) {
        float px[3] = {0.25f, 0.5f, 0.75f};
        config->getProcessor("scene_linear", cs)->getDefaultCPUProcessor()->applyRGB(px);
        config->getProcessor(cs, "scene_linear")->getDefaultCPUProcessor()->applyRGB(px);
        EXPECT_NEAR(px[0], 0.25f, 1e-5f) << cs;
        EXPECT_NEAR(px[1], 0.5f, 1e-5f) << cs;
        EXPECT_NEAR(px[2], 0.75f, 1e-5f) << cs;
    }
}

TEST(OcioConfig, UnknownDisplayAndViewNameTheKnownOnes) {
    ::unsetenv("OCIO");
    try {
        check_display_view("sRBG", "Standard");
        FAIL() << "no error";
    } catch (const Error& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("'sRBG'"), std::string::npos) << m;
        EXPECT_NE(m.find("'Rec.709'"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'sRGB'"), std::string::npos) << m;
    }
    try {
        check_display_view("sRGB", "Standrd");
        FAIL() << "no error";
    } catch (const Error& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("'ACES 1.0 - SDR Video'"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'Standard'"), std::string::npos) << m;
    }
}

TEST(OcioConfig, OcioEnvironmentVariableIsHonoured) {
    test::ScratchDir dir;
    std::string text(builtin_ocio_config());
    // Rename the sRGB display: "  sRGB:" at the start of its line under displays.
    const std::string from = "\n  sRGB:\n", to = "\n  Studio Monitor:\n";
    auto at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), to);
    text.replace(text.find("active_displays: [sRGB,"), 23, "active_displays: [Studio Monitor,");
    const std::string path = dir.file("studio.ocio");
    std::ofstream(path) << text;
    {
        ScopedOcioEnv env(path);
        EXPECT_EQ(list_displays(), (std::vector<std::string>{"Studio Monitor", "Rec.709"}));
        EXPECT_EQ(active_ocio_config_source(), "$OCIO=" + path);
        EXPECT_THROW(check_display_view("sRGB", "Standard"), Error);
        EXPECT_NO_THROW(check_display_view("Studio Monitor", "Standard"));
    }
    {
        ScopedOcioEnv env(dir.file("missing.ocio"));
        try {
            list_displays();
            FAIL() << "no error";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("$OCIO=" + dir.file("missing.ocio")), std::string::npos) << e.what();
        }
    }
}
