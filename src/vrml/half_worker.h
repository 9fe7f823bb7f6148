#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace fdp::vrml {

// One helper thread that parses the second half of a window while the lexer's thread parses the first
// (bulk_number_reader.h). Internal to src/vrml.
class HalfWorker {
public:
    HalfWorker();
    HalfWorker(const HalfWorker&) = delete;
    HalfWorker& operator=(const HalfWorker&) = delete;
    // Waits for the job under way, if any, and ends the thread.
    ~HalfWorker();

    // Runs `job`, which wait() waits for, then `after`, which it does not: the next job starts once it is done.
    void start(std::function<void()> job, std::function<void()> after = {});
    void wait();

private:
    void loop();

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_finished;
    std::function<void()> m_job;
    std::function<void()> m_after;
    bool m_done = true;
    bool m_quit = false;
    std::thread m_thread;
};

}  // namespace fdp::vrml
