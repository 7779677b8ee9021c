// Every C++ allocation of 4 MiB and more is offered to the kernel as transparent huge pages
// (madvise MADV_HUGEPAGE on its 2 MiB-aligned interior), the policy VoxelBuffer already had for
// voxels, here for the rest: meshes, iso-surfaces, surface samples, films, distance fields.
//
// Why: on this VM a first touch of fresh memory costs about 9 us per 4 KiB page: 80 MB of
// surface samples took 0.18 s to fault in, 0.007 s with huge pages (the kernel's THP mode is
// "madvise", so memory gets huge pages only when asked). A compare of a 512^3 scan touches over
// a gigabyte. Blocks come from malloc and go back to free as before; the advice only changes
// the page size the kernel backs them with, never what the program sees.
//
// Replacing the global operator new/delete pair is the standard's own hook for this
// ([new.delete], "replaceable"); the array, nothrow and sized forms of libstdc++ forward to
// these two.
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kAdviseFrom = 2 * kHugePage;  // the smallest block sure to hold a whole huge page

void advise_huge_pages(void* p, std::size_t bytes) {
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advisory: failure is harmless
}

}  // namespace

void* operator new(std::size_t bytes) {
    for (;;) {
        if (void* p = std::malloc(bytes ? bytes : 1)) {
            if (bytes >= kAdviseFrom) advise_huge_pages(p, bytes);
            return p;
        }
        std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

void* operator new[](std::size_t bytes) { return ::operator new(bytes); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
