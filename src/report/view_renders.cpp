#include "voxray/report/view_renders.h"

#include "voxray/integrator/render.h"

namespace voxray::report {

namespace {

// Everything a view's text says but its camera (film.spp is kept out of source_tables: compared
// on its own).
bool same_but_the_camera(const SceneDesc& a, const SceneDesc& b) {
    auto rest = [](const SceneDesc& d) {
        std::vector<std::pair<std::string, std::string>> tables;
        for (const auto& t : d.source_tables)
            if (t.first != "[camera]") tables.push_back(t);
        return tables;
    };
    return a.film.spp == b.film.spp && rest(a) == rest(b);
}

}  // namespace

Film render_film(const RenderScene& scene) {
    Film film(scene.desc.film.width, scene.desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film;
}

Film ViewRenders::render(SceneDesc view) {
    if (m_scene && same_but_the_camera(m_scene->desc, view)) {
        aim_camera(*m_scene, view);
    } else {
        view.meshes.insert(view.meshes.end(), m_meshes.begin(), m_meshes.end());
        m_scene.reset();  // one scene's BVHs at a time
        m_scene.emplace(build_scene(view, std::vector<Volume>{}));
    }
    return render_film(*m_scene);
}

}  // namespace voxray::report
