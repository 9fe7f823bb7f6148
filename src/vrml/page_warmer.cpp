#include "page_warmer.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace fdp::vrml {

void prefaultForWriting(const void* begin, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    static const std::uintptr_t page = std::uintptr_t(::sysconf(_SC_PAGESIZE));
    const std::uintptr_t from = (std::uintptr_t(begin) + page - 1) & ~(page - 1);
    const std::uintptr_t to = (std::uintptr_t(begin) + bytes) & ~(page - 1);
    if (to > from)
        ::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);  // a failure only costs speed
#else
    (void)begin;
    (void)bytes;
#endif
}

void PageWarmer::addBytes(const void* begin, std::size_t bytes)
{
    if (bytes == 0 || m_thread.joinable())
        return;
    m_regions.emplace_back(begin, bytes);
    m_bytes += bytes;
}

void PageWarmer::start(std::size_t minimumBytes)
{
    if (m_thread.joinable() || m_bytes < minimumBytes)
        return;
    m_thread = std::thread([regions = m_regions] {
        for (const auto& [begin, bytes] : regions)
            prefaultForWriting(begin, bytes);
    });
}

void PageWarmer::finish()
{
    if (m_thread.joinable())
        m_thread.join();
}

}  // namespace fdp::vrml
