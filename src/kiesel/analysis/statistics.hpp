#pragma once
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace kiesel::analysis {

// Mean, minimum, maximum, sum and count of a set of values (NaN for the mean, min and max of none).
struct Summary {
    double mean = std::numeric_limits<double>::quiet_NaN();
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    std::size_t count = 0;
};

inline Summary summarize(const std::vector<double>& v) {
    Summary s;
    if (v.empty()) return s;
    s.min = s.max = v.front();
    for (double x : v) {
        s.sum += x;
        s.min = std::min(s.min, x);
        s.max = std::max(s.max, x);
    }
    s.count = v.size();
    s.mean = s.sum / static_cast<double>(s.count);
    return s;
}

// Counts of `v` in `bins` equal bins over [lo, hi] (hi itself in the last bin); `outside` the rest.
struct Histogram {
    std::vector<double> counts;
    double outside = 0;
};

inline Histogram histogram(const std::vector<double>& v, int bins, double lo, double hi) {
    Histogram h;
    h.counts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0.0);
    const double width = (hi - lo) / static_cast<double>(h.counts.size());
    for (double x : v) {
        if (!(x >= lo && x <= hi) || width <= 0) {
            // a zero-width range (every value the same) puts them all in the one bin
            if (width <= 0 && x == lo)
                h.counts.front() += 1;
            else
                h.outside += 1;
            continue;
        }
        std::size_t k = static_cast<std::size_t>((x - lo) / width);
        if (k >= h.counts.size()) k = h.counts.size() - 1;
        h.counts[k] += 1;
    }
    return h;
}

}  // namespace kiesel::analysis
