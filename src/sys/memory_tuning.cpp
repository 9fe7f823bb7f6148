#include "memory_tuning.h"

#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace fdp::sys {

void relaunchWithMemoryTuning(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
    const char* current = std::getenv("GLIBC_TUNABLES");
    if (std::getenv("FDP_NO_RELAUNCH") || (current && std::strstr(current, "glibc.malloc.hugetlb")))
        return;
    std::string tunables = current && *current ? std::string(current) + ":" : std::string();
    // hugetlb=1: madvise(MADV_HUGEPAGE) on the heap; a high mmap threshold keeps big blocks in the heap, so
    // memory freed after parsing is reused by flattening instead of being faulted in again. arena_max=1: the
    // threads that build surfaces and coarse triangles allocate from that same heap too, instead of arenas of
    // their own whose fresh 4 KiB pages cost a page fault each (a tenth of a 100k load, a quarter of an upload).
    // The few large blocks each of them allocates make the shared lock cheap.
    tunables += "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=4294967295:glibc.malloc.arena_max=1";
    if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0)
        return;
    ::execv("/proc/self/exe", argv);
    // Still here: the re-exec failed. Run as we are.
#else
    (void)argv;
#endif
}

}  // namespace fdp::sys
