#include "voxray/camera/camera.h"

#include "voxray/core/error.h"

namespace voxray {

Camera::Camera(const CameraDesc& desc, int width, int height)
    : m_projection(desc.projection), m_width(width), m_height(height) {
    Vec3d forward = desc.look_at - desc.position;
    if (glm::length(forward) <= 0.0) throw Error("camera: position and look_at coincide");
    forward = glm::normalize(forward);
    Vec3d right = glm::cross(forward, desc.up);
    if (glm::length(right) < 1e-9) throw Error("camera: up is parallel to the view direction");
    right = glm::normalize(right);
    Vec3d up = glm::cross(right, forward);
    m_origin = Vec3f(desc.position);
    m_forward = Vec3f(forward);
    m_right = Vec3f(right);
    m_up = Vec3f(up);
    const double aspect = double(width) / double(height);
    if (m_projection == Projection::perspective) {
        if (!(desc.fov_deg > 0.0 && desc.fov_deg < 180.0))
            throw Error("camera: fov must be in (0, 180) degrees, got " + std::to_string(desc.fov_deg));
        m_half_h = float(std::tan(0.5 * desc.fov_deg * kPi / 180.0));
    } else {
        if (!(desc.view_height > 0.0)) throw Error("camera: orthographic view height must be positive");
        m_half_h = float(0.5 * desc.view_height);
    }
    m_half_w = float(m_half_h * aspect);
}

}  // namespace voxray
