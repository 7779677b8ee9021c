// Pinhole perspective and orthographic (parallel) cameras (seed 003 §4.11). Raster (0,0) is
// the top-left pixel corner; y grows downward in the image and `up` points up in the world.
#pragma once

#include "voxray/core/math.h"

namespace voxray {

enum class Projection { perspective, orthographic };

struct CameraDesc {
    Projection projection = Projection::perspective;
    Vec3d position{0.0, -400.0, 0.0};
    Vec3d look_at{0.0};
    Vec3d up{0.0, 0.0, 1.0};
    double fov_deg = 30.0;      // perspective: vertical field of view
    double view_height = 0.0;   // orthographic: world height of the image (mm); 0 = auto
};

class Camera {
public:
    Camera(const CameraDesc& desc, int width, int height);

    // Ray through raster position (x, y) in pixels (fractional: x + 0.5 is a pixel centre).
    Ray generate(float x, float y) const {
        const float u = (2.f * x / float(m_width) - 1.f) * m_half_w;
        const float v = (1.f - 2.f * y / float(m_height)) * m_half_h;
        if (m_projection == Projection::perspective)
            return Ray{m_origin, glm::normalize(m_forward + u * m_right + v * m_up)};
        return Ray{m_origin + u * m_right + v * m_up, m_forward};
    }

    const Vec3f& forward() const { return m_forward; }

private:
    Projection m_projection;
    int m_width, m_height;
    Vec3f m_origin, m_forward, m_right, m_up;
    float m_half_w, m_half_h;  // half extent of the image plane at distance 1 (or in mm)
};

}  // namespace voxray
