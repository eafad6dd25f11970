// The executables' heap is backed by transparent huge pages, and keeps what it frees for the next use.
//
// Why: loading a character touches megabytes of fresh memory (the file's bytes, tinygltf's copy of the
// binary chunk and its JSON tree, the decoded arrays, the skinning data). Every first touch of a 4 KiB page
// is a page fault, and under virtualisation a fault is expensive: 11-15 us each on the 2-core VM this was
// measured on, where a 2 MiB huge page costs about 0.1-0.2 ms, i.e. 20-40 times less per byte. Opening the
// 28k-vertex Xbot took 2,500 faults and more than half of its 50 ms of CPU in them; a 446k-vertex GLB took
// 41,000 faults and 0.75 s. glibc can do this itself (the `glibc.malloc.hugetlb=1` tunable, with larger
// `mmap_threshold` and `top_pad`), but tunables are read from the environment before start-up only, so the
// executables set the same policy here:
//
// - At start-up (a constructor, before main): blocks below 32 MiB come from the heap instead of fresh
//   mmaps, the heap grows 64 MiB at a time and keeps up to 128 MiB of freed memory, so a freed block's
//   pages serve the next allocation instead of being faulted in again. A batch run reuses one file's pages
//   for the next on the same worker (by default every file faulted all its pages in anew: 37 % of a
//   batch's CPU time, and the faults and munmaps of threads of one process contend on its address space);
//   growing a thread's arena 64 MiB at a time also makes its mprotect calls, which block the other
//   threads' faults while they run, rare (318 calls of 133 us over 40 files before, strace -c).
// - The heap is madvise(MADV_HUGEPAGE)d as it grows: operator new checks, at the cost of a comparison,
//   whether the main heap's end moved past the part already advised. A block from a thread's arena
//   advises that arena's heap (glibc aligns each such heap to its maximum size, 64 MiB on 64-bit systems).
//   Blocks of 32 MiB and more are mmapped by malloc; their own whole huge pages are advised.
// - A thread heap's first huge page never gets one: glibc writes the heap's header there before any advice.
//   The first block operator new sees in a new thread heap parks the rest of that page (kept, untouched),
//   so the thread's allocations lie beyond it. Before, each batch worker and each clip-bounds worker
//   faulted its first 2 MiB in 4 KiB pages: five test characters with --jobs 2 took 1,444 faults, now 440.
//
// All of it is a hint: where transparent huge pages are disabled or glibc lays out its heap differently,
// madvise fails or advises memory that was never going to fault, and nothing else changes. Memory still
// comes from malloc and returns to free, so every other allocator behaviour (and Valgrind's view of it) is
// unchanged. Sanitizer and fuzzer builds do not link this file: their runtimes replace operator new.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;        // x86-64 and arm64 (4 KiB base pages)
constexpr std::size_t kMmapThreshold = std::size_t(32) << 20;        // glibc's largest (HEAP_MAX_SIZE / 2)
constexpr std::uintptr_t kThreadHeapSize = std::uintptr_t(64) << 20; // glibc's HEAP_MAX_SIZE on 64-bit
constexpr std::size_t kMaxThreadHeaps = 256;

std::uintptr_t g_mainHeapBegin = 0;                         // set before main; 0 if unknown
std::atomic<std::uintptr_t> g_mainHeapAdvised{0};           // the main heap is advised up to here
std::atomic<std::uintptr_t> g_threadHeaps[kMaxThreadHeaps]; // bases of the thread heaps advised so far

// Only the whole huge pages inside [begin, end): for a block in a mapping of its own.
void adviseWholeHugePages(std::uintptr_t begin, std::uintptr_t end)
{
    begin = (begin + kHugePage - 1) & ~(kHugePage - 1);
    end &= ~(kHugePage - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // a hint: failure is harmless
}

std::uintptr_t mainHeapEnd()
{
    return reinterpret_cast<std::uintptr_t>(sbrk(0)); // glibc answers sbrk(0) from its cache, no system call
}

// The heap grows by brk into a new mapping without the advice; advising all of the new part (not only its
// whole huge pages) lets the kernel merge it with the advised part below, so the huge page that straddles
// the old end becomes eligible too. After a trim the mark follows the end down.
void followMainHeap(std::uintptr_t end)
{
    static const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
    std::uintptr_t advised = g_mainHeapAdvised.load(std::memory_order_relaxed);
    while (end != advised) {
        if (g_mainHeapAdvised.compare_exchange_weak(advised, end, std::memory_order_relaxed)) {
            if (end > advised) {
                const std::uintptr_t begin = advised & ~(page - 1);
                madvise(reinterpret_cast<void*>(begin), ((end + page - 1) & ~(page - 1)) - begin, MADV_HUGEPAGE);
            }
            return;
        }
    }
}

// True when `block` is the first seen of a new thread heap (which this call advised).
bool adviseThreadHeap(std::uintptr_t block)
{
    const std::uintptr_t base = block & ~(kThreadHeapSize - 1);
    for (std::atomic<std::uintptr_t>& slot : g_threadHeaps) {
        std::uintptr_t seen = slot.load(std::memory_order_relaxed);
        if (seen == 0 && slot.compare_exchange_strong(seen, base, std::memory_order_relaxed)) {
            // The whole reservation, including the part glibc has not made writable yet: mprotect keeps
            // the advice when it opens more of it.
            madvise(reinterpret_cast<void*>(base), kThreadHeapSize, MADV_HUGEPAGE);
            return true;
        }
        if (seen == base)
            return false;
    }
    // More heaps than slots: the rest keep 4 KiB pages.
    return false;
}

// True when `block` is the first block of a new thread heap.
bool adviseBlock(void* block, std::size_t size)
{
    const auto address = reinterpret_cast<std::uintptr_t>(block);
    if (size >= kMmapThreshold) {
        adviseWholeHugePages(address, address + size); // malloc mmapped it on its own
        return false;
    }
    if (g_mainHeapBegin == 0)
        return false;
    const std::uintptr_t end = mainHeapEnd();
    if (address >= g_mainHeapBegin && address < end) {
        if (end != g_mainHeapAdvised.load(std::memory_order_relaxed))
            followMainHeap(end);
        return false;
    }
    return adviseThreadHeap(address);
}

__attribute__((constructor)) void configureHeap()
{
    mallopt(M_MMAP_THRESHOLD, int(kMmapThreshold));
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
    // Before any thread exists, the main arena is all of malloc's non-mmapped memory: the heap begins that
    // far below the break.
    const std::uintptr_t end = mainHeapEnd();
    const std::size_t heap = mallinfo2().arena;
    if (end == std::uintptr_t(-1) || heap == 0 || heap > end)
        return;
    g_mainHeapBegin = end - heap;
    g_mainHeapAdvised.store(g_mainHeapBegin, std::memory_order_relaxed);
    followMainHeap(end);
    // The heap begins inside a huge page that its mapping does not wholly cover, so nothing there can get
    // one: without this, the first megabytes allocated (the file's bytes) took 4 KiB faults. A block of
    // one huge page, kept and never touched, moves the next allocations past that page's end; it costs
    // address space only.
    static void* const skipped = std::malloc(kHugePage);
    (void)skipped;
}

std::atomic<void*> g_parked[2 * kMaxThreadHeaps]; // kept reachable: blocks never freed (below)
std::atomic<std::size_t> g_parkedCount{0};

void park(void* block)
{
    const std::size_t slot = g_parkedCount.fetch_add(1, std::memory_order_relaxed);
    if (slot < 2 * kMaxThreadHeaps)
        g_parked[slot].store(block, std::memory_order_relaxed);
}

// `block`, of `size` bytes, is the first seen of a new thread heap. glibc wrote the heap's header (and
// the first small blocks of the thread, which Qt takes with malloc) into the heap's first huge page before
// the advice, so that page is made of 4 KiB pages for good: a batch worker took 512 faults of 4 KiB there,
// about 6 ms. A block over the rest of that page, and `block` itself when it reaches into it, are kept and
// never touched (address space only), so this allocation and the next ones lie beyond it.
void* leaveFirstHugePage(void* block, std::size_t size)
{
    const auto address = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t firstPageEnd = (address & ~(kThreadHeapSize - 1)) + kHugePage;
    // A block larger than a few huge pages is kept where it is: moving it would cost its size in address
    // space of a 64 MiB heap to save at most one huge page of 4 KiB faults.
    if (address >= firstPageEnd || size > 4 * kHugePage)
        return block;
    if (address + size < firstPageEnd)
        if (void* rest = std::malloc(firstPageEnd - (address + size)))
            park(rest);
    void* moved = std::malloc(size == 0 ? 1 : size);
    if (!moved)
        return block;
    park(block);
    return moved;
}

void* allocate(std::size_t size)
{
    for (;;) {
        if (void* block = std::malloc(size == 0 ? 1 : size)) {
            if (!adviseBlock(block, size))
                return block;
            return leaveFirstHugePage(block, size);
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
