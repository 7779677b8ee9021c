// libFuzzer target: the OpenVDB reader on arbitrary bytes (seeds: tests/data/malformed-vdb).
// The reader checks the file's outer structure itself (src/volume/io/vdb_header.cpp) before
// libopenvdb sees it; what remains is OpenVDB's own tree reader, and two of its habits on a
// corrupt tree are handled here rather than reported as findings (docs/openvdb.md "Errors"):
#include <cstdlib>
#include <new>

#include "fuzz_util.h"

// 1. OpenVDB 10 leaks the node it was reading when a corrupt tree makes it throw (RootNode and
//    InternalNode::readTopology allocate the child before reading it, without an owner): a
//    library bug, one node (up to 270 KB) per corrupt file, suppressed by the library's name so
//    that every other leak is still found (tests/lsan.supp says the same for the unit tests).
extern "C" const char* __lsan_default_suppressions() { return "leak:libopenvdb.so\n"; }

// 2. OpenVDB allocates compressed-chunk sizes it reads from the tree unchecked (new char[n] with
//    n from the file). In a normal build that is std::bad_alloc, which the reader turns into a
//    voxray::Error; under ASan/libFuzzer it would abort as "allocation-size-too-big" or
//    "malloc limit". These replacement operators restore the normal behaviour for this fuzzer
//    only: a request above kLimit throws std::bad_alloc. They sit on malloc/free, which ASan
//    still checks (overflows, use after free, leaks).
namespace {
constexpr size_t kLimit = size_t(256) << 20;
void* checked_alloc(size_t n) {
    if (n > kLimit) throw std::bad_alloc();
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* checked_aligned(size_t n, std::align_val_t a) {
    if (n > kLimit) throw std::bad_alloc();
    const size_t al = size_t(a);
    if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al + (n ? 0 : al))) return p;
    throw std::bad_alloc();
}
}  // namespace

void* operator new(size_t n) { return checked_alloc(n); }
void* operator new[](size_t n) { return checked_alloc(n); }
void* operator new(size_t n, const std::nothrow_t&) noexcept {
    try { return checked_alloc(n); } catch (...) { return nullptr; }
}
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
    try { return checked_alloc(n); } catch (...) { return nullptr; }
}
void* operator new(size_t n, std::align_val_t a) { return checked_aligned(n, a); }
void* operator new[](size_t n, std::align_val_t a) { return checked_aligned(n, a); }
void* operator new(size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try { return checked_aligned(n, a); } catch (...) { return nullptr; }
}
void* operator new[](size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try { return checked_aligned(n, a); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    voxray::fuzz::fuzz_file("input.vdb", data, size);
    return 0;
}
