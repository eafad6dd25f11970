// The executables' heap policy (app/common/large_page_allocation.cpp), linked into this test as into them:
// memory from operator new works in the main thread and in many worker threads, and a worker's blocks never
// lie in the first huge page of its thread heap (which glibc's header leaves to 4 KiB pages: a worker's
// first megabytes took a 4 KiB fault each before). Skipped where the policy is not linked (sanitizer builds).

#include <QTest>

#include <cstdint>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
constexpr std::uintptr_t kThreadHeap = std::uintptr_t(64) << 20;
constexpr std::size_t kSizes[] = {24, 4096, 200000, 1 << 20, 3 << 20, 9 << 20};

struct Block {
    std::uintptr_t address;
    std::size_t size;
};

// Allocates, fills and checks blocks of every size; returns where they were.
std::vector<Block> allocateAndUse()
{
    std::vector<Block> blocks;
    std::vector<std::unique_ptr<unsigned char[]>> kept;
    for (int round = 0; round < 3; ++round)
        for (std::size_t size : kSizes) {
            auto block = std::make_unique<unsigned char[]>(size);
            std::memset(block.get(), 0x5a, size);
            if (block[0] != 0x5a || block[size - 1] != 0x5a)
                return {};
            blocks.push_back({reinterpret_cast<std::uintptr_t>(block.get()), size});
            kept.push_back(std::move(block));
        }
    return blocks;
}

} // namespace

class TestLargePageAllocation : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
#ifndef RIGSCOPE_LARGE_PAGES
        QSKIP("the heap policy is not linked into this build (sanitizers replace operator new)");
#endif
    }

    void mainThreadBlocksWork() { QCOMPARE(allocateAndUse().size(), std::size(kSizes) * 3); }

    void workerBlocksLeaveTheirHeapsFirstHugePage()
    {
        const auto mainHeapEnd = reinterpret_cast<std::uintptr_t>(sbrk(0));
        int inThreadHeaps = 0;
        for (int t = 0; t < 6; ++t) {
            std::vector<Block> blocks;
            std::thread([&] { blocks = allocateAndUse(); }).join();
            QCOMPARE(blocks.size(), std::size(kSizes) * 3);
            for (const Block& b : blocks) {
                if (b.address < mainHeapEnd + kThreadHeap)
                    continue; // the main heap (shared when glibc gives a thread the main arena)
                ++inThreadHeaps;
                const std::uintptr_t offset = b.address & (kThreadHeap - 1);
                QVERIFY2(offset >= kHugePage,
                         qPrintable(QStringLiteral("a %1-byte block at offset %2 of its thread heap")
                                        .arg(b.size)
                                        .arg(offset)));
            }
        }
        QVERIFY(inThreadHeaps > 0); // the case ran in thread heaps at all
    }
};

QTEST_GUILESS_MAIN(TestLargePageAllocation)
#include "test_large_page_allocation.moc"
