#pragma once
// A fixed pool of worker threads that runs one parallel loop at a time.
//
// parallel_for(count, fn) calls fn(item, worker) once for every item in
// [0, count), spread over the workers, and returns when all are done. Items are
// handed out dynamically (an atomic counter), so WHICH worker runs an item is
// not deterministic: callers keep results deterministic by making each item
// write only its own outputs (the pipeline: one item = one screen tile).
// `worker` is in [0, size()) and indexes per-worker scratch memory; the calling
// thread takes part as worker 0.
//
// Between loops a worker spins for a short while (kSpin) before it sleeps:
// a frame runs several short loops back to back, and waking a sleeping thread
// (on a VM: a halted virtual CPU) can cost more than a whole loop.
//
// The first exception thrown by fn is rethrown by parallel_for in the calling
// thread after every worker has stopped (the remaining items are skipped).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rasterlab {

class ThreadPool {
public:
    // threads <= 0: one per hardware thread (std::thread::hardware_concurrency, at least 1).
    explicit ThreadPool(int threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const noexcept { return static_cast<int>(threads_.size()) + 1; }

    using Body = std::function<void(int item, int worker)>;
    void parallel_for(int count, const Body& fn);

    static int hardware_threads() noexcept;

private:
    void worker_main(int worker);
    void run_items(int worker);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable start_cv_, done_cv_;
    // Written under mutex_ (so the condition variables work); atomic so that
    // a worker (or the caller) can first spin on them without the lock.
    std::atomic<std::uint64_t> generation_{0};  // bumped for every parallel_for
    std::atomic<int> active_{0};                // workers still inside the current loop
    std::atomic<bool> stop_{false};

    // The current loop (valid while active_ > 0 or the caller runs items).
    const Body* body_ = nullptr;
    int count_ = 0;
    std::atomic<int> next_{0};
    std::exception_ptr error_;
    std::atomic<bool> failed_{false};
};

}  // namespace rasterlab
