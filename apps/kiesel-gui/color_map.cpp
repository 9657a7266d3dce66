#include "color_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace kiesel::gui {

namespace {

// Viridis at 9 evenly spaced stops (matplotlib's table, rounded to bytes); linear in between.
constexpr Rgb kViridis[] = {{68, 1, 84},    {71, 44, 122}, {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                            {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}};
constexpr int kStops = sizeof(kViridis) / sizeof(kViridis[0]);

}  // namespace

Rgb ColorMap::at(double s) {
    if (!(s >= 0)) s = 0;  // also NaN
    if (s > 1) s = 1;
    const double x = s * (kStops - 1);
    const int i = std::min(int(x), kStops - 2);
    const double f = x - i;
    const Rgb& a = kViridis[i];
    const Rgb& b = kViridis[i + 1];
    auto mix = [f](std::uint8_t p, std::uint8_t q) { return std::uint8_t(std::lround(p + f * (q - p))); };
    return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

Rgb ColorMap::color(double v) const {
    if (std::isnan(v)) return {128, 128, 128};
    if (!(high_ > low_)) return at(0.5);
    return at((v - low_) / (high_ - low_));
}

std::vector<ColorMap::Tick> ColorMap::ticks(int inner) const {
    std::vector<Tick> out;
    out.push_back({low_, 0, format_value(low_)});
    const double span = high_ - low_;
    if (span > 0 && inner > 0 && std::isfinite(span)) {
        // A round step (1, 2 or 5 times a power of ten) that gives at most `inner` values inside.
        const double raw = span / (inner + 1);
        const double p = std::pow(10.0, std::floor(std::log10(raw)));
        double step = p;
        for (double m : {1.0, 2.0, 5.0, 10.0}) {
            step = m * p;
            if (step >= raw) break;
        }
        // At most inner + 2 steps: where the span is below the limits' rounding (equal speeds of
        // a symmetric packing, 1e-17 apart at 5 m/s) v + step == v, and the loop would not end.
        double v = std::ceil(low_ / step) * step;
        for (int n = 0; n < inner + 2 && v < high_ - 1e-9 * span; ++n, v += step) {
            // Not so near an end that the labels would overlap (an eighth of the bar).
            if (v <= low_ + 0.125 * span || v >= high_ - 0.125 * span) continue;
            const double value = std::abs(v) < 1e-12 * span ? 0.0 : v;  // no "-1.2e-17" for zero
            out.push_back({value, (value - low_) / span, format_value(value)});
        }
    }
    if (span != 0) out.push_back({high_, 1, format_value(high_)});
    return out;
}

Range value_range(const std::vector<double>& values, const std::vector<std::uint8_t>& use) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!use.empty() && (i >= use.size() || !use[i])) continue;
        const double v = values[i];
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo > hi) return {0, 1};
    return {lo, hi};
}

std::string format_value(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

}  // namespace kiesel::gui
