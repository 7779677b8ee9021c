#include "voxray/surface/embree_device.h"

#include <mutex>
#include <string>

#include "voxray/core/error.h"

namespace voxray {

namespace {

const char* embree_error_name(RTCError e) {
    switch (e) {
        case RTC_ERROR_NONE: return "no error";
        case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
        case RTC_ERROR_CANCELLED: return "cancelled";
        default: return "unknown error";
    }
}

}  // namespace

RTCDevice embree_device() {
    static RTCDevice device = [] {
        RTCDevice d = rtcNewDevice(nullptr);
        if (!d) throw Error(std::string("Embree: cannot create a device: ") + embree_error_name(rtcGetDeviceError(nullptr)));
        return d;
    }();
    return device;
}

void check_embree(const char* what) {
    const RTCError e = rtcGetDeviceError(embree_device());
    if (e != RTC_ERROR_NONE) throw Error(std::string("Embree: ") + what + ": " + embree_error_name(e));
}

}  // namespace voxray
