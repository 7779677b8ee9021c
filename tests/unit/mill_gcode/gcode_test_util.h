// Shared by the G-code reader's tests: the message a program fails with, and a point compare.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "voxray/core/error.h"
#include "voxray/mill/gcode/gcode.h"

namespace voxray::mill::test {

// The voxray::Error message of parsing `text` as file `file`, or "(no error)".
inline std::string gcode_error(const std::string& text, const std::string& file, const GcodeOptions& options = {}) {
    try {
        parse_gcode(text, file, options);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

inline void expect_near(const Vec3d& got, const Vec3d& want, double tol) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

}  // namespace voxray::mill::test
