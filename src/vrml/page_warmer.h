#pragma once

#include <cstddef>
#include <thread>
#include <utility>
#include <vector>

namespace fdp::vrml {

// Faults in, on a thread of its own, the pages of buffers that the caller is about to fill for the first time,
// so that the kernel clears them on another core while the caller computes (fresh pages are the largest single
// cost of loading a big model). Only the memory's residency changes, never its contents, so the buffers may be
// written (or even reallocated) while it runs. Where the kernel cannot (Linux before 5.14, other systems) it
// does nothing. The destructor waits for the thread.
class PageWarmer {
public:
    PageWarmer() = default;
    PageWarmer(const PageWarmer&) = delete;
    PageWarmer& operator=(const PageWarmer&) = delete;
    ~PageWarmer() { finish(); }

    // Adds the unused capacity of `v` (from its size on, up to `count` elements past its start); call before
    // start().
    template <typename T>
    void add(const std::vector<T>& v, std::size_t count)
    {
        if (count > v.size() && v.capacity() >= count)
            addBytes(v.data() + v.size(), (count - v.size()) * sizeof(T));
    }
    void addBytes(const void* begin, std::size_t bytes);
    // Starts the thread when the buffers added hold at least `minimumBytes`: below that a thread costs more
    // than it saves.
    void start(std::size_t minimumBytes = std::size_t(8) << 20);
    void finish();

private:
    std::vector<std::pair<const void*, std::size_t>> m_regions;
    std::size_t m_bytes = 0;
    std::thread m_thread;
};

// Faults in the pages that lie wholly inside [begin, begin + bytes) as if written, on the calling thread.
void prefaultForWriting(const void* begin, std::size_t bytes);

}  // namespace fdp::vrml
