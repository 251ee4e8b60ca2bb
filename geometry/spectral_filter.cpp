#include "geometry/spectral_filter.hpp"

#include "geometry/fft.hpp"

#include <numbers>

namespace trackdyn::geometry {

std::vector<double> apply_gain(const std::vector<double>& y, double dx, bool periodic,
                               const Gain& G) {
    const std::size_t n = y.size();
    std::vector<double> e = y;
    if (!periodic) e.insert(e.end(), y.rbegin(), y.rend());
    const std::size_t m = e.size();
    cvec Y = dft_real(e);
    const double dw = 2 * std::numbers::pi / (static_cast<double>(m) * dx);
    for (std::size_t k = 0; k < m; ++k) {
        // Signed frequency of bin k; the Nyquist bin (k = m/2) is taken as positive.
        const double kk =
            (2 * k <= m) ? static_cast<double>(k) : static_cast<double>(k) - static_cast<double>(m);
        Y[k] *= G(kk * dw);
    }
    std::vector<double> r = idft_real(Y);
    r.resize(n);
    return r;
}

} // namespace trackdyn::geometry
