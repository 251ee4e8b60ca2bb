#pragma once
// Filtering a uniformly sampled signal by a gain G(Omega) applied to its DFT: the one kernel
// behind the chord inversion and the EN 13848 band filters. A real, non-negative G is a
// zero-phase filter.
#include <complex>
#include <functional>
#include <vector>

namespace trackdyn::geometry {

// G(Omega) for signed Omega [rad/m]; must satisfy G(-Omega) = conj G(Omega) for a real result.
using Gain = std::function<std::complex<double>(double omega)>;

// periodic: y is one period. Otherwise y is extended by its mirror image (y0..yN-1, yN-1..y0),
// which is continuous at both joins, and the first N samples of the result are returned.
std::vector<double> apply_gain(const std::vector<double>& y, double dx, bool periodic,
                               const Gain& G);

} // namespace trackdyn::geometry
