#include "picking.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace fdp::render {

namespace {

// Occlusion mode keeps this many of the nearest candidates per scan; only when all of them are hidden and more
// were seen does it scan again for the next ones.
constexpr std::size_t kOcclusionBatch = 256;
// Below this many vertices the helper thread is not worth waking (a few microseconds, more on a loaded machine):
// one thread scans 100k vertices in about 100 us (bench/pick_bench.cpp).
constexpr std::size_t kParallelMinVertices = 100'000;
// The unit of work the two threads take turns at: about 30 us, the longest the caller waits for the helper.
constexpr std::size_t kChunkVertices = 32 * 1024;
// The scan's cheap box test is widened by this many pixels so that rounding never makes it stricter than the
// exact per-candidate test.
constexpr float kBoxSlack = 1.0f;

struct Candidate {
    float depth;
    float distance2;  // squared screen distance from the cursor
    int surface;
    int vertex;
    glm::vec2 pixel;
};

// The order of preference: nearest to the viewer, then nearest to the cursor, then lowest surface and vertex.
bool before(const Candidate& a, const Candidate& b)
{
    if (a.depth != b.depth)
        return a.depth < b.depth;
    if (a.distance2 != b.distance2)
        return a.distance2 < b.distance2;
    if (a.surface != b.surface)
        return a.surface < b.surface;
    return a.vertex < b.vertex;
}

// The `capacity` most preferred candidates offered that come strictly after `after` (all of them without it),
// as a max-heap on `before`. Memory is bounded by the capacity, never by the vertex count.
class BestCandidates {
public:
    BestCandidates(std::size_t capacity, const Candidate* after) : m_capacity(capacity), m_after(after)
    {
        m_heap.reserve(capacity);
    }

    void offer(const Candidate& c)
    {
        if (m_after && !before(*m_after, c))
            return;
        if (m_heap.size() < m_capacity) {
            m_heap.push_back(c);
            std::push_heap(m_heap.begin(), m_heap.end(), before);
            return;
        }
        m_dropped = true;
        if (!before(c, m_heap.front()))
            return;
        std::pop_heap(m_heap.begin(), m_heap.end(), before);
        m_heap.back() = c;
        std::push_heap(m_heap.begin(), m_heap.end(), before);
    }

    void merge(const BestCandidates& other)
    {
        m_dropped = m_dropped || other.m_dropped;
        for (const Candidate& c : other.m_heap)
            offer(c);
    }

    // True when a candidate was left out for lack of room.
    bool dropped() const { return m_dropped; }

    std::vector<Candidate> takeSorted()
    {
        std::sort_heap(m_heap.begin(), m_heap.end(), before);
        return std::move(m_heap);
    }

private:
    std::size_t m_capacity;
    const Candidate* m_after;
    std::vector<Candidate> m_heap;
    bool m_dropped = false;
};

#if defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define FDP_PICK_SIMD 1
#endif
#endif

#if FDP_PICK_SIMD
using V4 = float __attribute__((vector_size(16)));
using M4 = std::int32_t __attribute__((vector_size(16)));
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "positions must be packed floats");

V4 splat(float f) { return V4{f, f, f, f}; }

bool anyLane(const M4& m)
{
    std::uint64_t lo, hi;
    std::memcpy(&lo, &m, 8);
    std::memcpy(&hi, reinterpret_cast<const char*>(&m) + 8, 8);
    return (lo | hi) != 0;
}

// Four packed vec3 (x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3) into x, y and z lanes. Every shuffle takes two
// lanes of each operand, so each is one shufps on x86.
void load4(const glm::vec3* p, V4& x, V4& y, V4& z)
{
    V4 a, b, c;
    std::memcpy(&a, reinterpret_cast<const char*>(p), 16);
    std::memcpy(&b, reinterpret_cast<const char*>(p) + 16, 16);
    std::memcpy(&c, reinterpret_cast<const char*>(p) + 32, 16);
    const V4 x23 = __builtin_shufflevector(b, c, 2, 2, 5, 5);
    x = __builtin_shufflevector(a, x23, 0, 3, 4, 6);
    const V4 y01 = __builtin_shufflevector(a, b, 1, 1, 4, 4);
    const V4 y23 = __builtin_shufflevector(b, c, 3, 3, 6, 6);
    y = __builtin_shufflevector(y01, y23, 0, 2, 4, 6);
    const V4 z01 = __builtin_shufflevector(a, b, 2, 2, 5, 5);
    const V4 z23 = __builtin_shufflevector(c, c, 0, 0, 3, 3);
    z = __builtin_shufflevector(z01, z23, 0, 2, 4, 6);
}
#endif

struct Setup {
    glm::mat4 screen;  // world -> (x * w, y * w, depth * w, w), device pixels
    glm::vec2 cursor;
    float radius2;
    float width, height;
    // The cursor's square (radius + slack) clipped to the viewport, in pixels.
    float boxX0, boxX1, boxY0, boxY1;
};

// The exact test of a vertex that passed the scan's box test.
void consider(const Setup& s, const glm::vec3& p, int surface, int vertex, BestCandidates& best)
{
    const glm::vec4 h = s.screen * glm::vec4(p, 1.0f);
    if (!(h.w > 0.0f))
        return;
    const glm::vec2 pixel(h.x / h.w, h.y / h.w);
    if (!(pixel.x >= 0.0f && pixel.x <= s.width && pixel.y >= 0.0f && pixel.y <= s.height))
        return;
    const glm::vec2 d = pixel - s.cursor;
    const float distance2 = d.x * d.x + d.y * d.y;
    if (!(distance2 <= s.radius2))
        return;
    const float depth = h.z / h.w;
    if (!(depth >= 0.0f && depth <= 1.0f))
        return;
    best.offer({depth, distance2, surface, vertex, pixel});
}

// The hot loop: per vertex only x, y and w of the screen transform, compared against the box scaled by w, so
// there is no division and no branch that depends on the data except on the rare hits. A vertex with w <= 0
// (behind the eye) can only pass when the box is empty or degenerate; consider() rejects it anyway.
// With GCC or Clang it runs four vertices at a time in 128-bit vectors (SSE2 on x86-64, NEON on ARM), which
// the compilers do not find on their own at -O2 because of the 3-float stride.
void scanSurface(const Setup& s, const glm::vec3* positions, std::size_t begin, std::size_t end, int surface,
                 BestCandidates& best)
{
    const float ax = s.screen[0][0], bx = s.screen[1][0], cx = s.screen[2][0], dx = s.screen[3][0];
    const float ay = s.screen[0][1], by = s.screen[1][1], cy = s.screen[2][1], dy = s.screen[3][1];
    const float aw = s.screen[0][3], bw = s.screen[1][3], cw = s.screen[2][3], dw = s.screen[3][3];
    const float x0 = s.boxX0, x1 = s.boxX1, y0 = s.boxY0, y1 = s.boxY1;
    auto inside = [&](const glm::vec3& p) {
        const float x = ax * p.x + bx * p.y + cx * p.z + dx;
        const float y = ay * p.x + by * p.y + cy * p.z + dy;
        const float w = aw * p.x + bw * p.y + cw * p.z + dw;
        return (x >= x0 * w) & (x <= x1 * w) & (y >= y0 * w) & (y <= y1 * w);
    };

    std::size_t i = begin;
#if FDP_PICK_SIMD
    constexpr std::size_t kGroups = 4;  // per test for any hit: 16 vertices
    const V4 vax = splat(ax), vbx = splat(bx), vcx = splat(cx), vdx = splat(dx);
    const V4 vay = splat(ay), vby = splat(by), vcy = splat(cy), vdy = splat(dy);
    const V4 vaw = splat(aw), vbw = splat(bw), vcw = splat(cw), vdw = splat(dw);
    const V4 vx0 = splat(x0), vx1 = splat(x1), vy0 = splat(y0), vy1 = splat(y1);
    for (; i + 4 * kGroups <= end; i += 4 * kGroups) {
        M4 masks[kGroups];
        M4 any{};
        for (std::size_t g = 0; g < kGroups; ++g) {
            V4 px, py, pz;
            load4(positions + i + 4 * g, px, py, pz);
            const V4 x = vax * px + vbx * py + vcx * pz + vdx;
            const V4 y = vay * px + vby * py + vcy * pz + vdy;
            const V4 w = vaw * px + vbw * py + vcw * pz + vdw;
            masks[g] = (x >= vx0 * w) & (x <= vx1 * w) & (y >= vy0 * w) & (y <= vy1 * w);
            any |= masks[g];
        }
        if (!anyLane(any))
            continue;
        for (std::size_t g = 0; g < kGroups; ++g) {
            for (std::size_t lane = 0; lane < 4; ++lane) {
                const std::size_t k = i + 4 * g + lane;
                if (masks[g][lane])
                    consider(s, positions[k], surface, int(k), best);
            }
        }
    }
#endif
    for (; i < end; ++i) {
        if (inside(positions[i]))
            consider(s, positions[i], surface, int(i), best);
    }
}

// Scans the vertices numbered [begin, end) when the pickable surfaces' vertices are numbered one after another.
void scanRange(const Setup& s, std::span<const PickSurface> surfaces, std::size_t begin, std::size_t end,
               BestCandidates& best)
{
    std::size_t offset = 0;
    for (std::size_t k = 0; k < surfaces.size() && offset < end; ++k) {
        const PickSurface& surface = surfaces[k];
        if (!surface.pickable)
            continue;
        const std::size_t n = surface.positions.size();
        const std::size_t from = std::max(begin, offset), to = std::min(end, offset + n);
        if (from < to)
            scanSurface(s, surface.positions.data(), from - offset, to - offset, int(k), best);
        offset += n;
    }
}

// A scan shared out in chunks: whoever is free takes the next one.
struct ScanJob {
    const Setup& setup;
    std::span<const PickSurface> surfaces;
    std::size_t total;
    std::atomic<std::size_t> next{0};
    BestCandidates helperBest;  // touched only by the helper thread while it is in the job

    void work(BestCandidates& best)
    {
        for (;;) {
            const std::size_t begin = next.fetch_add(kChunkVertices, std::memory_order_relaxed);
            if (begin >= total)
                return;
            scanRange(setup, surfaces, begin, std::min(begin + kChunkVertices, total), best);
        }
    }
};

// One helper thread for every pick in the process, started on the first big one and parked between picks. A
// thread per pick would cost 25-60 us to start and join; worse, on a loaded machine the pick would wait for a
// helper the scheduler has not run yet. Here the calling thread takes chunks itself and only waits for a chunk
// the helper is in the middle of: a pick is never much slower than on one thread, and about twice as fast when
// the second core is free. Serves one pick at a time; concurrent picks scan on their own threads.
class ScanHelper {
public:
    // Null when there is no second core or no thread to be had.
    static ScanHelper* instance()
    {
        static ScanHelper* helper = [] {
            if (std::thread::hardware_concurrency() < 2)
                return static_cast<ScanHelper*>(nullptr);
            static ScanHelper instance;
            return instance.m_thread.joinable() ? &instance : nullptr;
        }();
        return helper;
    }

    // Lets the helper join `job`; false when it is busy with another pick.
    bool offer(ScanJob* job)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        if (m_job || m_busy)
            return false;
        m_job = job;
        m_wake.notify_one();
        return true;
    }

    // After the caller has run out of chunks: makes sure the helper is out of `job` (or never enters it).
    void withdraw(ScanJob* job)
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        if (m_job == job)
            m_job = nullptr;
        m_left.wait(lock, [this] { return !m_busy; });
    }

    ~ScanHelper()
    {
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            m_stop = true;
        }
        m_wake.notify_one();
        if (m_thread.joinable())
            m_thread.join();
    }

private:
    ScanHelper()
    {
        try {
            m_thread = std::thread([this] { run(); });
        } catch (const std::system_error&) {
            // Stays unjoinable: instance() reports no helper.
        }
    }

    void run()
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        for (;;) {
            m_wake.wait(lock, [this] { return m_stop || m_job; });
            if (m_stop)
                return;
            ScanJob* job = m_job;
            m_job = nullptr;
            m_busy = true;
            lock.unlock();
            job->work(job->helperBest);
            lock.lock();
            m_busy = false;
            m_left.notify_all();
        }
    }

    std::mutex m_mutex;
    std::condition_variable m_wake, m_left;
    ScanJob* m_job = nullptr;
    bool m_busy = false;
    bool m_stop = false;
    std::thread m_thread;
};

BestCandidates collect(const Setup& s, std::span<const PickSurface> surfaces, std::size_t total, std::size_t capacity,
                       const Candidate* after)
{
    BestCandidates best(capacity, after);
    ScanHelper* helper = total >= kParallelMinVertices ? ScanHelper::instance() : nullptr;
    if (!helper) {
        scanRange(s, surfaces, 0, total, best);
        return best;
    }
    ScanJob job{s, surfaces, total, {0}, BestCandidates(capacity, after)};
    const bool shared = helper->offer(&job);
    job.work(best);
    if (shared) {
        helper->withdraw(&job);
        best.merge(job.helperBest);
    }
    return best;
}

// Depth buffer reads, at most one per pixel: a sampler may be a GPU read-back.
class DepthCache {
public:
    DepthCache(const DepthSampler& sampler, const Setup& s)
        : m_sampler(sampler), m_width(int(s.width)), m_height(int(s.height))
    {}

    // Whether a vertex at window depth `depth` shows at `pixel`: its own pixel first (one read for the usual
    // visible vertex), then the 8 around it. A vertex on a silhouette (the lip contour seen from the side) shares
    // its pixel with nearer parts of its own surface, but a neighbour shows what lies behind; a vertex hidden
    // behind a surface has that surface all around it and stays hidden.
    bool visible(const glm::vec2& pixel, float depth, float tolerance)
    {
        const int cx = int(std::floor(pixel.x)), cy = int(std::floor(pixel.y));
        if (depth <= at(cx, cy) + tolerance)
            return true;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if ((dx || dy) && depth <= at(cx + dx, cy + dy) + tolerance)
                    return true;
        return false;
    }

    float at(int px, int py)
    {
        const int x = std::clamp(px, 0, m_width - 1);
        const int y = std::clamp(py, 0, m_height - 1);
        const long long key = static_cast<long long>(y) * m_width + x;
        for (const auto& [k, value] : m_samples) {
            if (k == key)
                return value;
        }
        const float value = m_sampler(x, y);
        m_samples.emplace_back(key, value);
        return value;
    }

private:
    const DepthSampler& m_sampler;
    int m_width, m_height;
    std::vector<std::pair<long long, float>> m_samples;
};

PickResult resultOf(const Candidate& c, std::span<const PickSurface> surfaces, const glm::vec3& eye, bool occluded)
{
    PickResult r;
    r.surface = c.surface;
    r.vertex = c.vertex;
    r.depth = c.depth;
    const glm::vec3 p = surfaces[std::size_t(c.surface)].positions[std::size_t(c.vertex)];
    const glm::vec3 d = p - eye;
    r.viewDistance = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    r.screenDistance = std::sqrt(c.distance2);
    r.occluded = occluded;
    return r;
}

}  // namespace

PickResult pickVertex(const Camera& camera, const Viewport& viewport, std::span<const PickSurface> surfaces,
                      const PickQuery& query, const DepthSampler* depth)
{
    if (viewport.width <= 0 || viewport.height <= 0 || !(query.radius >= 0.0f))
        return {};
    Setup s;
    s.screen = camera.screenMatrix(viewport);
    s.cursor = query.cursor;
    s.radius2 = query.radius * query.radius;
    s.width = float(viewport.width);
    s.height = float(viewport.height);
    s.boxX0 = std::max(query.cursor.x - query.radius - kBoxSlack, 0.0f);
    s.boxX1 = std::min(query.cursor.x + query.radius + kBoxSlack, s.width);
    s.boxY0 = std::max(query.cursor.y - query.radius - kBoxSlack, 0.0f);
    s.boxY1 = std::min(query.cursor.y + query.radius + kBoxSlack, s.height);
    if (!(s.boxX0 <= s.boxX1 && s.boxY0 <= s.boxY1))
        return {};

    std::size_t total = 0;
    for (const PickSurface& surface : surfaces) {
        if (surface.pickable)
            total += surface.positions.size();
    }
    if (total == 0)
        return {};

    const glm::vec3 eye = camera.eye();
    const bool haveSampler = depth != nullptr && bool(*depth);
    if (!haveSampler || !query.occlusion) {
        std::vector<Candidate> best = collect(s, surfaces, total, 1, nullptr).takeSorted();
        if (best.empty())
            return {};
        bool occluded = false;
        if (haveSampler) {
            occluded = !DepthCache(*depth, s).visible(best.front().pixel, best.front().depth, query.depthTolerance);
        }
        return resultOf(best.front(), surfaces, eye, occluded);
    }

    // Nearest first; the first that is not behind the depth buffer wins, so a pick usually reads one sample.
    DepthCache cache(*depth, s);
    Candidate last{};
    const Candidate* after = nullptr;
    for (;;) {
        BestCandidates batch = collect(s, surfaces, total, kOcclusionBatch, after);
        const bool more = batch.dropped();
        const std::vector<Candidate> sorted = batch.takeSorted();
        for (const Candidate& c : sorted) {
            if (cache.visible(c.pixel, c.depth, query.depthTolerance))
                return resultOf(c, surfaces, eye, false);
        }
        if (!more || sorted.empty())
            return {};
        last = sorted.back();
        after = &last;
    }
}

}  // namespace fdp::render
