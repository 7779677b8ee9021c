// 3MF through lib3mf 1.8 (Debian lib3mf-dev), by its flat C interface. The geometry that counts
// is the build: each build item places a mesh or components object with a transform, and
// components nest (with their own transforms). Model units are converted to millimetres.
#include <Model/COM/NMR_DLLInterfaces.h>

#include <vector>

#include "mesh_readers.h"

namespace voxray::mesh_io {
namespace {

using namespace NMR;

// Owns one lib3mf object and releases it.
class Handle {
public:
    Handle() = default;
    ~Handle() {
        if (m_p) lib3mf_release(m_p);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    PLib3MFBase** out() { return &m_p; }
    PLib3MFBase* get() const { return m_p; }

private:
    PLib3MFBase* m_p = nullptr;
};

// lib3mf's transform is 3 rows of 4: p' = M[:, 0:3] p + M[:, 3].
struct Affine {
    float m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    Vec3f apply(const Vec3f& p) const {
        Vec3f r;
        for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2] * p.z + m[i][3];
        return r;
    }
    // this * other (other applied first)
    Affine then_inner(const MODELTRANSFORM& t) const {
        Affine r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 4; ++j) {
                float s = j == 3 ? m[i][3] : 0.0f;
                for (int k = 0; k < 3; ++k) s += m[i][k] * t.m_fFields[k][j];
                r.m[i][j] = s;
            }
        return r;
    }
};

class Reader3mf {
public:
    Reader3mf(const std::string& name, const MeshReadOptions& options, MeshFile& file)
        : m_name(name), m_options(options), m_file(file), m_merge(file.mesh) {}

    [[noreturn]] void fail(PLib3MFBase* instance, const std::string& what) {
        DWORD code = 0;
        LPCSTR message = nullptr;
        std::string detail;
        if (instance && lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message && *message)
            detail = std::string(": ") + message;
        throw Error(m_name + ": 3MF: " + what + detail + (code ? " (lib3mf error " + std::to_string(code) + ")" : ""));
    }

    void read(std::string_view bytes) {
        Handle model;
        if (lib3mf_createmodel(model.out()) != LIB3MF_OK) fail(nullptr, "cannot create a lib3mf model");
        Handle reader;
        if (lib3mf_model_queryreader(model.get(), "3mf", reader.out()) != LIB3MF_OK) fail(model.get(), "no 3MF reader");
        std::vector<BYTE> copy(bytes.begin(), bytes.end());  // lib3mf takes a non-const buffer
        if (lib3mf_reader_readfrombuffer(reader.get(), copy.data(), copy.size()) != LIB3MF_OK)
            fail(reader.get(), "cannot read the package");
        DWORD warnings = 0;
        if (lib3mf_reader_getwarningcount(reader.get(), &warnings) == LIB3MF_OK && warnings)
            m_file.warnings.push_back("lib3mf reported " + std::to_string(warnings) + " warning(s) while reading");
        copy = {};

        DWORD unit = MODELUNIT_MILLIMETER;
        lib3mf_model_getunit(model.get(), &unit);
        float scale = 1.0f;
        switch (unit) {
            case MODELUNIT_MICROMETER: scale = 0.001f; break;
            case MODELUNIT_MILLIMETER: scale = 1.0f; break;
            case MODELUNIT_CENTIMETER: scale = 10.0f; break;
            case MODELUNIT_INCH: scale = 25.4f; break;
            case MODELUNIT_FOOT: scale = 304.8f; break;
            case MODELUNIT_METER: scale = 1000.0f; break;
            default: m_file.warnings.push_back("unknown 3MF unit " + std::to_string(unit) + ": taken as millimetres");
        }
        Affine root;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 4; ++j) root.m[i][j] *= scale;

        Handle items;
        if (lib3mf_model_getbuilditems(model.get(), items.out()) != LIB3MF_OK) fail(model.get(), "cannot list build items");
        int count = 0;
        for (BOOL more = false; lib3mf_builditemiterator_movenext(items.get(), &more) == LIB3MF_OK && more;) {
            Handle item;
            if (lib3mf_builditemiterator_getcurrent(items.get(), item.out()) != LIB3MF_OK) fail(items.get(), "bad build item");
            Handle object;
            if (lib3mf_builditem_getobjectresource(item.get(), object.out()) != LIB3MF_OK)
                fail(item.get(), "a build item has no object");
            Affine placed = root;
            BOOL has = false;
            if (lib3mf_builditem_hasobjecttransform(item.get(), &has) == LIB3MF_OK && has) {
                MODELTRANSFORM t;
                if (lib3mf_builditem_getobjecttransform(item.get(), &t) != LIB3MF_OK) fail(item.get(), "bad build transform");
                placed = root.then_inner(t);
            }
            add_object(object.get(), placed, 0);
            ++count;
        }
        if (count == 0) m_file.warnings.push_back("3MF build has no items: no triangles");
    }

private:
    void add_object(PLib3MFBase* object, const Affine& to_mm, int depth) {
        if (depth > 32) throw Error(m_name + ": 3MF: components nest deeper than 32 levels (a cycle?)");
        BOOL is_mesh = false, is_components = false;
        lib3mf_object_ismeshobject(object, &is_mesh);
        lib3mf_object_iscomponentsobject(object, &is_components);
        if (is_mesh) {
            DWORD nv = 0, nt = 0;
            if (lib3mf_meshobject_getvertexcount(object, &nv) != LIB3MF_OK ||
                lib3mf_meshobject_gettrianglecount(object, &nt) != LIB3MF_OK)
                fail(object, "cannot count a mesh's vertices");
            check_memory(m_file.mesh.size_bytes() + uint64_t(nv) * (sizeof(MODELMESHVERTEX) + sizeof(Vec3f) + 32) +
                             uint64_t(nt) * (sizeof(MODELMESHTRIANGLE) + sizeof(Triangle)),
                         m_options, at_byte(m_name, 0), std::to_string(nv) + " vertices and " + std::to_string(nt) + " triangles");
            std::vector<MODELMESHVERTEX> v(nv);
            std::vector<MODELMESHTRIANGLE> t(nt);
            DWORD got = 0;
            if (nv && lib3mf_meshobject_getvertices(object, v.data(), nv, &got) != LIB3MF_OK) fail(object, "cannot read vertices");
            if (nt && lib3mf_meshobject_gettriangleindices(object, t.data(), nt, &got) != LIB3MF_OK)
                fail(object, "cannot read triangles");
            std::vector<uint32_t> map(nv);
            for (DWORD i = 0; i < nv; ++i)
                map[i] = m_merge.add(to_mm.apply(Vec3f(v[i].m_fPosition[0], v[i].m_fPosition[1], v[i].m_fPosition[2])));
            for (const MODELMESHTRIANGLE& tri : t) {
                if (tri.m_nIndices[0] >= nv || tri.m_nIndices[1] >= nv || tri.m_nIndices[2] >= nv)
                    throw Error(m_name + ": 3MF: a triangle refers to a vertex past the mesh's " + std::to_string(nv));
                m_file.mesh.triangles.push_back({map[tri.m_nIndices[0]], map[tri.m_nIndices[1]], map[tri.m_nIndices[2]]});
            }
        } else if (is_components) {
            DWORD n = 0;
            if (lib3mf_componentsobject_getcomponentcount(object, &n) != LIB3MF_OK) fail(object, "cannot count components");
            for (DWORD i = 0; i < n; ++i) {
                Handle component;
                if (lib3mf_componentsobject_getcomponent(object, i, component.out()) != LIB3MF_OK)
                    fail(object, "cannot read a component");
                Handle inner;
                if (lib3mf_component_getobjectresource(component.get(), inner.out()) != LIB3MF_OK)
                    fail(component.get(), "a component has no object");
                Affine placed = to_mm;
                BOOL has = false;
                if (lib3mf_component_hastransform(component.get(), &has) == LIB3MF_OK && has) {
                    MODELTRANSFORM t;
                    if (lib3mf_component_gettransform(component.get(), &t) != LIB3MF_OK)
                        fail(component.get(), "bad component transform");
                    placed = to_mm.then_inner(t);
                }
                add_object(inner.get(), placed, depth + 1);
            }
        }
    }

    const std::string& m_name;
    const MeshReadOptions& m_options;
    MeshFile& m_file;
    VertexMerger m_merge;
};

}  // namespace

void read_3mf(std::string_view bytes, const std::string& name, const MeshReadOptions& options, MeshFile& file) {
    Reader3mf(name, options, file).read(bytes);
}

}  // namespace voxray::mesh_io
