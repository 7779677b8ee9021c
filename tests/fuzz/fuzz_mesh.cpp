// libFuzzer target: the mesh readers (STL, OBJ, PLY, 3MF, gzip) and the diagnostics on arbitrary
// bytes, from memory (seeds: tests/data/meshes/seeds). Only voxray::Error is an accepted outcome.
#include <cstdint>
#include <string>

#include "voxray/core/error.h"
#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/mesh/read_mesh.h"

// lib3mf 1.8.1 leaks 160 bytes of libzip state per zip entry on every package it reads (seen with
// a valid 3-entry package, all lib3mf objects released). Not ours and not fixable here, so
// LeakSanitizer ignores leaks whose allocation comes from libzip.
extern "C" const char* __lsan_default_suppressions() { return "leak:libzip.so\n"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    voxray::MeshReadOptions options;
    options.max_memory_bytes = size_t(8) << 20;  // keep libFuzzer's malloc limit out of reach
    try {
        voxray::MeshFile f = voxray::read_mesh_bytes(std::string(reinterpret_cast<const char*>(data), size), "input", options);
        voxray::MeshDiagnostics d = voxray::diagnose_mesh(f.mesh);
        volatile double sink = d.signed_volume_mm3 + double(d.problems.size());
        (void)sink;
    } catch (const voxray::Error&) {
    }
    return 0;
}
