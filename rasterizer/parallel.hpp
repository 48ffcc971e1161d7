// A fork-join loop over [0, n) in contiguous chunks: the calling thread is
// worker 0, each other worker a std::thread of its own. Each chunk's
// results go to its own slot, so callers that concatenate slots in order
// get the same output for every thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace lw {

// Worker threads for a request (0: all cores).
inline int worker_count(int requested) {
    if (requested > 0) return requested;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : int(std::min(hw, 64u));
}

// body(worker, chunk, begin, end) for chunks of [0, n); worker < workers
// (for per-worker scratch). Returns the number of chunks.
// Chunks are many more than workers (for balance) and fixed by n alone.
template <class Body>
size_t parallel_chunks(size_t n, int threads, size_t chunk_size, Body&& body) {
    const size_t chunks = n == 0 ? 0 : (n + chunk_size - 1) / chunk_size;
    const int workers = int(std::min<size_t>(size_t(worker_count(threads)), chunks));
    if (workers <= 1) {
        for (size_t c = 0; c < chunks; ++c) body(0, c, c * chunk_size, std::min(n, (c + 1) * chunk_size));
        return chunks;
    }
    std::atomic<size_t> next{0};
    std::vector<std::exception_ptr> errors(static_cast<size_t>(workers));
    auto work = [&](int w) {
        try {
            for (size_t c; (c = next.fetch_add(1)) < chunks;)
                body(w, c, c * chunk_size, std::min(n, (c + 1) * chunk_size));
        } catch (...) {
            errors[size_t(w)] = std::current_exception();
            next = chunks;
        }
    };
    std::vector<std::thread> pool;  // workers 1.., and this thread is worker 0
    for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
    return chunks;
}

// body(i) for every i in [0, n), one at a time per worker (for a few big
// tasks). When some throw, the lowest i's exception is rethrown after all
// end: the one a loop in order would have stopped at.
template <class Body>
void parallel_each(size_t n, int threads, Body&& body) {
    std::vector<std::exception_ptr> errors(n);
    parallel_chunks(n, threads, 1, [&](int, size_t i, size_t, size_t) {
        try {
            body(i);
        } catch (...) {
            errors[i] = std::current_exception();
        }
    });
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

// a(workers) and b(workers) at once, each with every worker (so the one
// that ends last has them all), or with one worker a then b. Each is
// deterministic for any worker count, so the pair is too; an exception from
// either is rethrown after both end.
template <class A, class B>
void side_by_side(int threads, A&& a, B&& b) {
    const int n = worker_count(threads);
    if (n < 2) {
        a(1);
        b(1);
        return;
    }
    std::exception_ptr b_error;
    std::thread other([&] {
        try {
            b(n);
        } catch (...) {
            b_error = std::current_exception();
        }
    });
    try {
        a(n);
    } catch (...) {
        other.join();
        throw;
    }
    other.join();
    if (b_error) std::rethrow_exception(b_error);
}

}  // namespace lw
