#pragma once
// Python's random.Random(seed).uniform(a, b), reproduced exactly: MT19937
// seeded by init_by_array with the seed's 32-bit words, and random() =
// (a * 2^26 + b) / 2^53 from two draws. It lets the benchmark build the B1
// lattice of ../shared/bench/gen_lattice.py in memory, identical to the
// file, for sizes (10M particles) whose text files would take minutes.
#include <array>
#include <cstdint>

namespace kiesel::bench {

class PythonRandom {
public:
    explicit PythonRandom(std::uint32_t seed) {
        init_genrand(19650218u);
        const std::uint32_t key[1] = {seed};
        std::uint32_t i = 1, j = 0;
        for (int k = kN; k > 0; --k) {
            mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525u)) + key[j] + j;
            ++i;
            if (++j >= 1) j = 0;
            if (i >= kN) {
                mt_[0] = mt_[kN - 1];
                i = 1;
            }
        }
        for (int k = kN - 1; k > 0; --k) {
            mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941u)) - i;
            if (++i >= kN) {
                mt_[0] = mt_[kN - 1];
                i = 1;
            }
        }
        mt_[0] = 0x80000000u;
    }

    double random() {
        const std::uint32_t a = next() >> 5, b = next() >> 6;
        return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * random(); }

private:
    static constexpr int kN = 624, kM = 397;
    void init_genrand(std::uint32_t s) {
        mt_[0] = s;
        for (index_ = 1; index_ < kN; ++index_)
            mt_[index_] =
                1812433253u * (mt_[index_ - 1] ^ (mt_[index_ - 1] >> 30)) + static_cast<std::uint32_t>(index_);
    }
    std::uint32_t next() {
        if (index_ >= kN) {
            for (int k = 0; k < kN; ++k) {
                const std::uint32_t y = (mt_[k] & 0x80000000u) | (mt_[(k + 1) % kN] & 0x7fffffffu);
                mt_[k] = mt_[(k + kM) % kN] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
            }
            index_ = 0;
        }
        std::uint32_t y = mt_[index_++];
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c5680u;
        y ^= (y << 15) & 0xefc60000u;
        y ^= y >> 18;
        return y;
    }
    std::array<std::uint32_t, kN> mt_{};
    int index_ = kN + 1;
};

}  // namespace kiesel::bench
