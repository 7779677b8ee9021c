// The G and M codes the reader accepts, their modal groups (RS274/NGC, as LinuxCNC numbers
// them), and what the common unsupported ones are, so an error can say why.
#include <cstdio>

#include "gcode_detail.h"

namespace voxray::mill::gcode_detail {
namespace {

constexpr const char* kAcceptedG =
    "G0 G1 G2 G3 G4 G17 G18 G19 G20 G21 G40 G43 G49 G53 G54-G59 G61 G61.1 G64 G69 G80 G90 G90.1 G91 G91.1 G94 "
    "G97 G98 G99";
constexpr const char* kAcceptedM = "M0 M1 M2 M3 M4 M5 M6 M7 M8 M9 M30";

}  // namespace

int g_group(int code10) {
    switch (code10) {
        case 40: case 530: return 0;                     // non-modal: dwell, machine coordinates
        case 0: case 10: case 20: case 30: case 800: return 1;  // motion (G80 cancels it)
        case 170: case 180: case 190: return 2;         // plane
        case 900: case 910: return 3;                   // distance mode
        case 901: case 911: return 4;                   // arc centre distance mode
        case 940: return 5;                             // feed mode (units per minute only)
        case 200: case 210: return 6;                   // units
        case 400: return 7;                             // cutter compensation off
        case 430: case 490: return 8;                   // tool length offset
        case 980: case 990: return 10;                  // canned-cycle return level (no cycles)
        case 540: case 550: case 560: case 570: case 580: case 590: return 12;  // work system
        case 610: case 611: case 640: return 13;        // path control
        case 970: return 14;                            // constant spindle speed
        case 690: return 16;                            // rotation off
        default: return -1;
    }
}

int m_group(int code10) {
    switch (code10) {
        case 0: case 10: case 20: case 300: return 4;   // stop, optional stop, end
        case 60: return 6;                              // tool change
        case 30: case 40: case 50: return 7;            // spindle
        case 70: case 80: case 90: return 8;            // coolant
        default: return -1;
    }
}

std::string code_name(char letter, int code10) {
    char text[32];
    if (code10 % 10) std::snprintf(text, sizeof text, "%c%d.%d", letter, code10 / 10, code10 % 10);
    else std::snprintf(text, sizeof text, "%c%d", letter, code10 / 10);
    return text;
}

std::string unsupported_g(int code10) {
    const int g = code10 / 10;
    const char* why = nullptr;
    if (g == 28 || g == 30) why = "return to a reference position: the simulation does not know the machine's home";
    else if (g == 41 || g == 42) why = "cutter radius compensation: post the program with compensation in the computer";
    else if ((g >= 81 && g <= 89) || g == 73 || g == 76) why = "canned cycle: post the program with cycles expanded";
    else if (g == 93) why = "inverse-time feed";
    else if (g == 95) why = "feed per revolution";
    else if (g == 92) why = "coordinate system offset";
    else if (g == 10) why = "data setting";
    else if (g == 68) why = "coordinate rotation";
    else if (g == 5) why = "splines";
    else if (g == 38) why = "probing";
    else if (g == 43 || g == 90 || g == 91) why = "this variant";
    return code_name('G', code10) + " is not supported" + (why ? std::string(" (") + why + ")" : std::string()) +
           "; accepted: " + kAcceptedG;
}

std::string unsupported_m(int code10) {
    const int m = code10 / 10;
    const char* why = nullptr;
    if (m == 98 || m == 99) why = "subprogram call";
    else if (m == 19) why = "spindle orientation";
    return code_name('M', code10) + " is not supported" + (why ? std::string(" (") + why + ")" : std::string()) +
           "; accepted: " + kAcceptedM;
}

}  // namespace voxray::mill::gcode_detail
