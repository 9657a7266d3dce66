#include "kiesel/analysis/mixing.hpp"

#include <cmath>
#include <limits>

namespace kiesel::analysis {

MixingIndices mixing_indices(const std::vector<std::size_t>& counts, std::size_t species, std::size_t min_per_cell) {
    MixingIndices m;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.lacey = m.rhodes = m.segregation_intensity = nan;
    if (species == 0) return m;
    const std::size_t cells = counts.size() / species;
    std::vector<std::size_t> kept;
    std::vector<double> per_species(species, 0);
    double total = 0, inverse_sum = 0;
    for (std::size_t c = 0; c < cells; ++c) {
        std::size_t n = 0;
        for (std::size_t s = 0; s < species; ++s) n += counts[c * species + s];
        if (n < min_per_cell || n == 0) continue;
        kept.push_back(c);
        total += static_cast<double>(n);
        inverse_sum += 1.0 / static_cast<double>(n);
        for (std::size_t s = 0; s < species; ++s) per_species[s] += static_cast<double>(counts[c * species + s]);
    }
    m.cells = kept.size();
    if (kept.empty()) return m;
    m.mean_per_cell = total / static_cast<double>(kept.size());
    if (kept.size() < 2) return m;
    const double k = static_cast<double>(kept.size());
    double lacey = 0, rhodes = 0, intensity = 0;
    int present = 0;
    for (std::size_t s = 0; s < species; ++s) {
        const double p = per_species[s] / total;
        if (p <= 0 || p >= 1) continue;
        double s2 = 0;
        for (std::size_t c : kept) {
            double n = 0;
            for (std::size_t q = 0; q < species; ++q) n += static_cast<double>(counts[c * species + q]);
            const double x = static_cast<double>(counts[c * species + s]) / n;
            s2 += (x - p) * (x - p);
        }
        s2 /= k;
        const double sigma0 = p * (1 - p), sigma_r = sigma0 * inverse_sum / k;
        lacey += (sigma0 - s2) / (sigma0 - sigma_r);
        rhodes += (std::sqrt(sigma0) - std::sqrt(s2)) / (std::sqrt(sigma0) - std::sqrt(sigma_r));
        intensity += s2 / sigma0;
        ++present;
    }
    if (present < 2) return m;
    m.lacey = lacey / present;
    m.rhodes = rhodes / present;
    m.segregation_intensity = intensity / present;
    return m;
}

}  // namespace kiesel::analysis
