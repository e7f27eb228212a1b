#include "rasterlab/thread_pool.hpp"

#include <atomic>
#include <chrono>

namespace rasterlab {

namespace {

// How long a thread busy-waits for the next loop (or for the end of the
// current one) before it blocks on a condition variable.
constexpr std::chrono::microseconds kSpin{200};

inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
}

// Spins until done() or kSpin has passed; the clock is read every 64 rounds.
template <class Done>
void spin_until(Done done) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int i = 1; !done(); ++i) {
        cpu_relax();
        if (i % 64 == 0 && std::chrono::steady_clock::now() > until) return;
    }
}

}  // namespace

int ThreadPool::hardware_threads() noexcept {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool::ThreadPool(int threads) {
    if (threads <= 0) threads = hardware_threads();
    threads_.reserve(static_cast<std::size_t>(threads - 1));
    for (int w = 1; w < threads; ++w) threads_.emplace_back([this, w] { worker_main(w); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    start_cv_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void ThreadPool::run_items(int worker) {
    for (;;) {
        if (failed_.load(std::memory_order_relaxed)) return;
        const int item = next_.fetch_add(1, std::memory_order_relaxed);
        if (item >= count_) return;
        try {
            (*body_)(item, worker);
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!error_) error_ = std::current_exception();
            failed_.store(true, std::memory_order_relaxed);
        }
    }
}

void ThreadPool::worker_main(int worker) {
    std::uint64_t seen = 0;
    for (;;) {
        spin_until([&] { return stop_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_relaxed) != seen; });
        {
            // Taken even after a successful spin: the lock orders the loop's
            // fields (body_, count_) before this worker reads them.
            std::unique_lock<std::mutex> lock(mutex_);
            start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        run_items(worker);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--active_ == 0) done_cv_.notify_one();
        }
    }
}

void ThreadPool::parallel_for(int count, const Body& fn) {
    if (count <= 0) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        body_ = &fn;
        count_ = count;
        next_.store(0, std::memory_order_relaxed);
        error_ = nullptr;
        failed_.store(false, std::memory_order_relaxed);
        active_ = static_cast<int>(threads_.size());
        ++generation_;
    }
    start_cv_.notify_all();
    run_items(0);
    std::exception_ptr error;
    spin_until([&] { return active_.load(std::memory_order_relaxed) == 0; });
    {
        std::unique_lock<std::mutex> lock(mutex_);
        done_cv_.wait(lock, [&] { return active_ == 0; });
        body_ = nullptr;
        error = error_;
        error_ = nullptr;
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace rasterlab
