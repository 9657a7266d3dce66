#pragma once
// Colours for per-particle values and the legend that explains them, without Qt: a value in
// [low, high] goes to a colour of the map (viridis, which stays readable in grey and for the
// colour-blind); the legend's labels are those limits and round values between them.
#include <cstdint>
#include <string>
#include <vector>

namespace kiesel::gui {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

class ColorMap {
public:
    ColorMap() = default;
    ColorMap(double low, double high) : low_(low), high_(high) {}

    double low() const { return low_; }
    double high() const { return high_; }
    void set_limits(double low, double high) { low_ = low, high_ = high; }

    // The colour of value v: low gives the map's first colour, high its last, values outside are
    // clamped; NaN (a particle without the quantity) is grey. With low == high every value gets the
    // middle colour.
    Rgb color(double v) const;
    // The colour at fraction s in [0, 1] of the map (the legend's bar).
    static Rgb at(double s);

    // The legend's labels from low (first) to high (last): the two limits and up to `inner` round
    // values between them (none within an eighth of the range of an end, where the labels would
    // overlap), each formatted with 3 significant digits.
    struct Tick {
        double value;
        double fraction;  // where it lies on the bar, 0 = low
        std::string label;
    };
    std::vector<Tick> ticks(int inner = 3) const;

private:
    double low_ = 0, high_ = 1;
};

// The limits of `values` over the entries where `use` is non-zero (all where `use` is empty),
// ignoring non-finite values; {0, 1} when there is none.
struct Range {
    double low = 0, high = 1;
};
Range value_range(const std::vector<double>& values, const std::vector<std::uint8_t>& use);

// A number as the legend and the pick panel print it: 3 significant digits ("%.3g").
std::string format_value(double v);

}  // namespace kiesel::gui
