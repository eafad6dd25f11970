// Large blocks are backed by transparent huge pages.
//
// Why: opening a production-size character touches a few hundred megabytes of fresh memory (the file's
// bytes, tinygltf's copy of the binary chunk, the decoded vertex arrays). With 4 KiB pages every first touch
// is a page fault, and under virtualisation a fault is expensive: loading a 54 MB, 446k-vertex GLB took
// 41,000 faults and 0.75 s of CPU, against 6,300 faults and 0.18 s with huge pages (glibc's own
// `glibc.malloc.hugetlb=1` tunable, measured with /usr/bin/time). That tunable can only be set from the
// environment before start-up, so the executables ask for the same thing here: every block of at least
// kLargeBlock bytes is madvise(MADV_HUGEPAGE)d before anything touches it. tinygltf's buffers benefit too:
// the executable's operator new replaces the one the shared libraries call.
//
// Only a hint: where transparent huge pages are disabled (or not built into the kernel), madvise fails and
// nothing changes. Memory still comes from malloc and returns to free, so every other allocator behaviour
// (and Valgrind's view of it) is unchanged. Sanitizer builds do not link this file: ASan replaces operator
// new itself.
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20; // x86-64 and arm64 (4 KiB base pages)
constexpr std::size_t kLargeBlock = 2 * kHugePage;            // the smallest block that always holds a whole huge page

void adviseHugePages(void* block, std::size_t size)
{
    const auto first = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t begin = (first + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t end = (first + size) & ~(kHugePage - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // a hint: failure is harmless
}

void* allocate(std::size_t size)
{
    for (;;) {
        if (void* block = std::malloc(size == 0 ? 1 : size)) {
            if (size >= kLargeBlock)
                adviseHugePages(block, size);
            return block;
        }
        // The standard's contract for operator new: call the new-handler until it gives up.
        std::new_handler handler = std::get_new_handler();
        if (!handler)
            throw std::bad_alloc();
        handler();
    }
}

} // namespace

void* operator new(std::size_t size)
{
    return allocate(size);
}

void* operator new[](std::size_t size)
{
    return allocate(size);
}

void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
    try {
        return allocate(size);
    } catch (...) {
        return nullptr;
    }
}

void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
    try {
        return allocate(size);
    } catch (...) {
        return nullptr;
    }
}

void operator delete(void* block) noexcept
{
    std::free(block);
}

void operator delete[](void* block) noexcept
{
    std::free(block);
}

void operator delete(void* block, std::size_t) noexcept
{
    std::free(block);
}

void operator delete[](void* block, std::size_t) noexcept
{
    std::free(block);
}

void operator delete(void* block, const std::nothrow_t&) noexcept
{
    std::free(block);
}

void operator delete[](void* block, const std::nothrow_t&) noexcept
{
    std::free(block);
}
