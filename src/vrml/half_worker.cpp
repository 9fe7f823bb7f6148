#include "half_worker.h"

#include <utility>

namespace fdp::vrml {

HalfWorker::HalfWorker() : m_thread([this] { loop(); }) {}

HalfWorker::~HalfWorker()
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_quit = true;
    }
    m_wake.notify_one();
    m_thread.join();
}

void HalfWorker::start(std::function<void()> job, std::function<void()> after)
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_job = std::move(job);
        m_after = std::move(after);
        m_done = false;
    }
    m_wake.notify_one();
}

void HalfWorker::wait()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    m_finished.wait(lock, [this] { return m_done; });
}

void HalfWorker::loop()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
        m_wake.wait(lock, [this] { return m_quit || m_job; });
        if (m_quit)
            return;
        std::function<void()> job = std::move(m_job);
        std::function<void()> after = std::move(m_after);
        m_job = nullptr;
        m_after = nullptr;
        lock.unlock();
        job();
        lock.lock();
        m_done = true;
        m_finished.notify_one();
        if (after) {
            lock.unlock();
            after();
            lock.lock();
        }
    }
}

}  // namespace fdp::vrml
