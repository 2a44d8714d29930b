// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Threads kept between the parallel phases of a Monte Carlo run, and between runs. A run of
// the EDR Monte Carlo has two such phases (the sampling and the summary's scan); starting
// and joining a thread for each phase took about 0.1 ms a phase on the project's machine,
// a hundredth of a 10^6-sample run on two cores. A kept thread waits for the next phase on an
// atomic word: spinning for half a millisecond (the phases of a run, and back-to-back runs,
// follow within that), then asleep (a futex).
//
// One owner runs one phase at a time (not thread-safe): the EDR Monte Carlo keeps one team
// in its scratch, as it keeps its columns.

#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace trajecta::core {

class Workers {
public:
    Workers() = default;
    ~Workers();
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;

    /// Calls job(t) for every t in [0, threads), t = 0 on the calling thread and the others
    /// on kept threads (started when first needed), and returns when every call has
    /// returned. The first exception a call throws is thrown here, once all have returned;
    /// should a thread fail to start (std::system_error), no call is made.
    template <class Job> void run(unsigned threads, Job&& job)
    {
        using J = std::remove_reference_t<Job>;
        // J may be const: the job is called as the caller passed it.
        runErased(threads, static_cast<const void*>(&job),
                  [](const void* j, unsigned t) { (*static_cast<J*>(const_cast<void*>(j)))(t); });
    }

    /// Threads started so far (besides the caller's).
    std::size_t kept() const { return m_threads.size(); }

private:
    using Call = void (*)(const void*, unsigned);
    void runErased(unsigned threads, const void* job, Call call);
    void loop(unsigned index, std::uint64_t seen);
    void record(std::exception_ptr e);

    std::vector<std::thread> m_threads; // thread i - 1 runs job(i)
    std::atomic<std::uint64_t> m_phase{0}; // bumped to start a phase
    std::atomic<unsigned> m_pending{0};    // kept threads still in the phase
    std::atomic<bool> m_stop{false};
    const void* m_job = nullptr;
    Call m_call = nullptr;
    unsigned m_active = 0; // threads of the phase, the caller's included
    std::mutex m_errorMutex;
    std::exception_ptr m_error;
};

} // namespace trajecta::core
