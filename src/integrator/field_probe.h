// Reads a multifield classification's field (scene/render_scene.h SceneField) at a sample of
// the drawn volume: the sample's index point p of the drawn grid maps to the field's grid by
// their world coordinates (q = F^-1 (o_d + A_d p - o_f), one affine map per ray step, set up
// once), so fields on other grids, spacings and origins line up where the world says they do.
// Points outside the field's grid read its `outside` value (and a zero gradient).
#pragma once

#include "voxray/scene/render_scene.h"
#include "voxray/volume/sampler.h"

namespace voxray {

class FieldProbe {
public:
    FieldProbe(const SceneField& field, const GridGeometry& drawn)
        : m_field(&field), m_sampler(*field.volume, field.sampling, field.sampling_data.get()),
          m_hi(Vec3f(field.volume->dims() - 1)), m_outside(field.outside) {
        const GridGeometry& g = field.volume->geometry();
        const Mat3d field_from_world = glm::inverse(g.world_from_index_linear());
        m_linear = glm::mat3(field_from_world * drawn.world_from_index_linear());
        m_offset = Vec3f(field_from_world * (drawn.origin - g.origin));
        m_gradient_to_world = glm::mat3(glm::transpose(field_from_world));
    }

    const SceneField& field() const { return *m_field; }

    // The field's index point of the drawn grid's index point p.
    Vec3f at(const Vec3f& p) const { return m_linear * p + m_offset; }

    float value(const Vec3f& p) const {
        const Vec3f q = at(p);
        return inside(q) ? m_sampler.value(q) : m_outside;
    }
    // grad of the field in world units (value per mm).
    Vec3f gradient(const Vec3f& p) const {
        const Vec3f q = at(p);
        return inside(q) ? m_gradient_to_world * m_sampler.gradient(q) : Vec3f(0.f);
    }

private:
    // Inside the grid, allowing for the rounding of the affine map at its faces.
    bool inside(const Vec3f& q) const {
        constexpr float e = 1e-4f;
        return q.x >= -e && q.y >= -e && q.z >= -e && q.x <= m_hi.x + e && q.y <= m_hi.y + e && q.z <= m_hi.z + e;
    }

    const SceneField* m_field;
    Sampler<float> m_sampler;
    glm::mat3 m_linear{1.f};
    Vec3f m_offset{0.f};
    glm::mat3 m_gradient_to_world{1.f};
    Vec3f m_hi;
    float m_outside;
};

}  // namespace voxray
