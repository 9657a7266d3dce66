// The device engine's own memory count (sim/device/device_memory.hpp),
// compiled here against Thrust's OpenMP backend as the device-host engine is.
#include <thrust/device_vector.h>

#include <gtest/gtest.h>

#define KIESEL_DEVICE_NS device_memory_test
#include "kiesel/sim/device/device_memory.hpp"

namespace {

using namespace kiesel::sim::device_memory_test;

TEST(DeviceMemory, MeteredVectorsCountTheirStorage) {
    MemoryMeter& m = memory_meter();
    const std::size_t base = m.current;
    {
        thrust::device_vector<double, MeteredAllocator<double>> v(1000);
        EXPECT_EQ(m.current - base, 8000u);
        v.resize(3000);
        EXPECT_EQ(m.current - base, 24000u);
        EXPECT_GE(m.peak, base + 24000u);
    }
    EXPECT_EQ(m.current, base);
}

// Lists grow as a bed compacts, so each build asks for slightly larger
// temporaries. Buffers not asked for again must be given back at the next
// trim; otherwise the cache holds every size ever asked for (at 100k
// particles this cost 150 B per particle before trim() existed).
TEST(DeviceMemory, PoolReusesBuffersAndGivesBackThoseNotAskedForAgain) {
    MemoryMeter& m = memory_meter();
    const std::size_t base = m.current;
    {
        TemporaryPool pool;
        char* a = pool.allocate(1000);
        pool.deallocate(a, 1000);
        char* b = pool.allocate(900);  // close enough in size: the same buffer
        EXPECT_EQ(b, a);
        pool.deallocate(b, 900);
        EXPECT_EQ(m.current - base, 1000u);
        for (int k = 1; k <= 10; ++k) {  // one "build" per k, each asking for more
            char* p = pool.allocate(1000 << k);
            pool.deallocate(p, 1000 << k);
            pool.trim();
        }
        EXPECT_EQ(m.current - base, 1000u << 10) << "only the last build's buffer stays cached";
    }
    EXPECT_EQ(m.current, base) << "the pool gives everything back when it goes";
}

// A list build's own peak (for the device memory limit), without losing the
// peak since the engine was made.
TEST(DeviceMemory, PeakWindowMeasuresItsStretchAndKeepsTheOverallPeak) {
    MemoryMeter& m = memory_meter();
    using Vec = thrust::device_vector<char, MeteredAllocator<char>>;
    { Vec big(50000); }  // an earlier, larger peak
    const std::size_t overall = m.peak, base = m.current;
    {
        const PeakWindow window(m);
        { Vec a(3000), b(2000); }
        Vec c(1000);
        EXPECT_EQ(window.peak() - base, 5000u) << "a and b together";
        EXPECT_EQ(m.current - base, 1000u);
    }
    EXPECT_EQ(m.peak, overall) << "the overall peak is put back";
}

}  // namespace
