// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "stats/workers.h"

#include <algorithm>
#include <chrono>

namespace trajecta::core {

namespace {

// How long a thread spins on a word before it sleeps on it. Waking a sleeping thread took
// 25 to 50 us on the project's virtual machine (its processor halted when idle), where a
// run's phases follow one another within a tenth of a millisecond; half a millisecond of
// spinning after each phase keeps the thread awake through a run and through back-to-back
// runs (a case's recorders, a slider), and lets it sleep when idle.
constexpr auto kSpin = std::chrono::microseconds(500);

inline void pause()
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Returns once `word` no longer holds `old`: spinning for kSpin, then asleep. The spinning
// yields the processor now and then, for when there are more threads than processors (the
// thread waited for may need this one's).
template <class T> void awaitChange(const std::atomic<T>& word, T old)
{
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (unsigned i = 1; word.load() == old; ++i) {
        pause();
        if (i % 256 == 0) {
            if (std::chrono::steady_clock::now() > until) {
                word.wait(old);
                return;
            }
            std::this_thread::yield();
        }
    }
}

} // namespace

Workers::~Workers()
{
    m_stop.store(true);
    m_phase.fetch_add(1);
    m_phase.notify_all();
    for (std::thread& t : m_threads)
        t.join();
}

void Workers::record(std::exception_ptr e)
{
    const std::lock_guard lock(m_errorMutex);
    if (!m_error)
        m_error = std::move(e);
}

void Workers::loop(unsigned index, std::uint64_t seen)
{
    for (;;) {
        awaitChange(m_phase, seen);
        seen = m_phase.load();
        if (m_stop.load())
            return;
        if (index < m_active) {
            try {
                m_call(m_job, index);
            } catch (...) {
                record(std::current_exception());
            }
        }
        // Every kept thread checks in, needed or not, so that the next phase's fields are
        // written only while all of them wait.
        if (m_pending.fetch_sub(1) == 1)
            m_pending.notify_one();
    }
}

void Workers::runErased(unsigned threads, const void* job, Call call)
{
    threads = threads ? threads : 1;
    m_error = nullptr;
    if (threads > 1) {
        // Missing threads first, waiting for the phase after the present one: should one
        // fail to start, nothing has been published and the exception leaves from here.
        while (m_threads.size() + 1 < threads) {
            const auto index = static_cast<unsigned>(m_threads.size() + 1);
            const std::uint64_t now = m_phase.load();
            m_threads.emplace_back([this, index, now] { loop(index, now); });
        }
        // The phase's fields are written before the phase number that publishes them, and
        // each thread reads them after it sees that number (sequentially consistent atomics).
        m_job = job;
        m_call = call;
        m_active = threads;
        m_pending.store(static_cast<unsigned>(m_threads.size()));
        m_phase.fetch_add(1);
        m_phase.notify_all();
    }
    try {
        call(job, 0);
    } catch (...) {
        record(std::current_exception());
    }
    for (unsigned left; (left = m_pending.load()) != 0;)
        awaitChange(m_pending, left);
    if (m_error)
        std::rethrow_exception(std::exchange(m_error, nullptr));
}

} // namespace trajecta::core
