#pragma once
// Device memory of the device engine, counted by the engine itself: every
// array it keeps (MeteredAllocator) and every temporary buffer Thrust takes
// for a sort or a scan (TemporaryPool, passed in the execution policy). The
// count is the same whether the engine is compiled for CUDA or for the host,
// so the memory per particle of a GPU run is known, to the byte, from a run
// on the host. cudaMemGetInfo adds the CUDA context and the allocator's
// rounding, which do not grow with the particle count.
//
// Part of the one device-engine source (the contract is at the top of
// device_engine.inl): it needs KIESEL_DEVICE_NS defined to the namespace of
// its compilation (CUDA, host, or a test's own), and apart from that only
// Thrust and the standard library.
#ifndef KIESEL_DEVICE_NS
#error "include kiesel/sim/device/device_engine.inl with KIESEL_DEVICE_NS defined (see there)"
#endif
#include <thrust/device_allocator.h>
#include <thrust/device_free.h>
#include <thrust/device_malloc.h>
#include <thrust/execution_policy.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <map>
#include <set>
#include <utility>

namespace kiesel::sim::KIESEL_DEVICE_NS {

// One meter per compiled engine (CUDA or host). Process-wide: it measures
// one engine when one engine is alive, as in the benchmarks.
struct MemoryMeter {
    std::atomic<std::size_t> current{0}, peak{0};
    void add(std::size_t bytes) {
        const std::size_t now = current += bytes;
        std::size_t seen = peak.load();
        while (now > seen && !peak.compare_exchange_weak(seen, now)) {
        }
    }
    void remove(std::size_t bytes) { current -= bytes; }
};
inline MemoryMeter& memory_meter() {
    static MemoryMeter meter;
    return meter;
}

// The peak of one stretch of work (a list build) on the meter; the meter's own peak, since the
// engine was made, is put back, raised by this one, when the window closes.
class PeakWindow {
public:
    explicit PeakWindow(MemoryMeter& meter) : meter_(meter), before_(meter.peak) { meter.peak = meter.current.load(); }
    ~PeakWindow() { meter_.peak = std::max(before_, meter_.peak.load()); }
    PeakWindow(const PeakWindow&) = delete;
    PeakWindow& operator=(const PeakWindow&) = delete;
    std::size_t peak() const { return meter_.peak; }

private:
    MemoryMeter& meter_;
    std::size_t before_;
};

// thrust::device_allocator that reports to the meter.
template <class T>
struct MeteredAllocator : thrust::device_allocator<T> {
    using base = thrust::device_allocator<T>;
    using pointer = typename base::pointer;
    using size_type = typename base::size_type;
    template <class U>
    struct rebind {
        using other = MeteredAllocator<U>;
    };
    MeteredAllocator() = default;
    template <class U>
    MeteredAllocator(const MeteredAllocator<U>&) {}
    pointer allocate(size_type n) {
        const pointer p = base::allocate(n);
        memory_meter().add(n * sizeof(T));
        return p;
    }
    void deallocate(pointer p, size_type n) noexcept {
        memory_meter().remove(n * sizeof(T));
        base::deallocate(p, n);
    }
};

// Thrust's temporary buffers (sort, scan, reduce), kept for reuse: a list
// rebuild asks for buffers of about the same sizes each time, and on CUDA
// this spares a cudaMalloc/cudaFree pair (each synchronising) per algorithm
// call. The cached bytes stay counted: the GPU holds them.
class TemporaryPool {
public:
    using value_type = char;
    TemporaryPool() = default;
    TemporaryPool(const TemporaryPool&) = delete;
    TemporaryPool& operator=(const TemporaryPool&) = delete;
    ~TemporaryPool() { release(); }

    char* allocate(std::ptrdiff_t n) {
        const auto bytes = static_cast<std::size_t>(n);
        const auto it = free_.lower_bound(bytes);
        if (it != free_.end() && it->first <= 2 * bytes + 4096) {  // close enough in size: reuse
            char* p = it->second;
            used_[p] = it->first;
            free_.erase(it);
            return p;
        }
        char* p = thrust::raw_pointer_cast(thrust::device_malloc<char>(bytes));
        memory_meter().add(bytes);
        used_[p] = bytes;
        return p;
    }
    void deallocate(char* p, std::size_t) {
        const auto it = used_.find(p);
        free_.emplace(it->second, p);
        used_.erase(it);
        reused_.insert(p);  // handed out since the last trim
    }
    // Gives back the cached buffers not handed out since the last trim. Called
    // after each list build: lists grow as a bed compacts, and the buffers of
    // earlier, smaller requests would otherwise stay cached for ever.
    void trim() {
        for (auto it = free_.begin(); it != free_.end();) {
            if (reused_.count(it->second)) {
                ++it;
                continue;
            }
            thrust::device_free(thrust::device_pointer_cast(it->second));
            memory_meter().remove(it->first);
            it = free_.erase(it);
        }
        reused_.clear();
    }
    // Gives every cached buffer back to the device.
    void release() {
        for (const auto& [bytes, p] : free_) {
            thrust::device_free(thrust::device_pointer_cast(p));
            memory_meter().remove(bytes);
        }
        free_.clear();
    }

private:
    std::multimap<std::size_t, char*> free_;
    std::map<char*, std::size_t> used_;
    std::set<char*> reused_;  // handed out since the last trim
};

// The device system's execution policy with its temporaries from a pool.
using PoolPolicy = decltype(thrust::device(std::declval<TemporaryPool&>()));

}  // namespace kiesel::sim::KIESEL_DEVICE_NS
