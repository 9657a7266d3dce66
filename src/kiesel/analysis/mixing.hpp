#pragma once
#include <cstddef>
#include <vector>

namespace kiesel::analysis {

// The mixing indices of samples (cells) holding particles of S species. counts[c * S + s] is the
// number of particles of species s in cell c; cells with fewer than `min_per_cell` particles
// are left out. For species s with overall number fraction p (over the cells kept), the
// fractions x_c in the cells, n_c their particle counts and K cells:
//   S^2      = (1/K) sum_c (x_c - p)^2            the variance over the samples
//   sigma0^2 = p (1 - p)                           fully segregated
//   sigmaR^2 = p (1 - p) (1/K) sum_c 1/n_c         random mix of samples of n_c particles: the
//                                                  expected S^2 of a random mix (binomial)
//   Lacey    M = (sigma0^2 - S^2) / (sigma0^2 - sigmaR^2)
//   Rhodes   M = (sigma0 - S) / (sigma0 - sigmaR)   (standard deviations in place of variances)
//   segregation intensity I = S^2 / sigma0^2       (Danckwerts: 1 segregated, ~0 mixed)
// each averaged over the species (for two species both give the same). NaN when fewer than two
// cells are kept or only one species is present.
struct MixingIndices {
    double lacey = 0, rhodes = 0, segregation_intensity = 0;
    std::size_t cells = 0;     // samples kept
    double mean_per_cell = 0;  // particles per kept sample
};

MixingIndices mixing_indices(const std::vector<std::size_t>& counts, std::size_t species, std::size_t min_per_cell);

}  // namespace kiesel::analysis
