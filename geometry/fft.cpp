#include "geometry/fft.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace trackdyn::geometry {

namespace {
bool power_of_two(std::size_t n) {
    return n > 0 && (n & (n - 1)) == 0;
}

// In place, radix-2, decimation in time; n a power of two.
void radix2(cvec& a, bool inverse) {
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    const double sign = inverse ? 1.0 : -1.0;
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double ang = sign * 2 * std::numbers::pi / static_cast<double>(len);
        // Twiddles computed directly (not by repeated multiplication) to keep round-off at
        // O(eps log n).
        for (std::size_t k = 0; k < len / 2; ++k) {
            const std::complex<double> w(std::cos(ang * static_cast<double>(k)),
                                         std::sin(ang * static_cast<double>(k)));
            for (std::size_t i = 0; i < n; i += len) {
                const auto u = a[i + k], v = a[i + k + len / 2] * w;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
            }
        }
    }
}

// Bluestein: X_k = conj(w_k) sum_n (x_n conj(w_n)) w_(k-n), w_m = exp(i pi m^2 / N).
cvec bluestein(const cvec& x, bool inverse) {
    const std::size_t n = x.size();
    std::size_t m = 1;
    while (m < 2 * n - 1) m <<= 1;
    const double sign = inverse ? 1.0 : -1.0;
    cvec w(n);
    for (std::size_t k = 0; k < n; ++k) {
        // k^2 mod 2N keeps the angle small (exact integer arithmetic), hence accurate.
        const auto k2 = static_cast<double>((k * k) % (2 * n));
        const double ang = sign * std::numbers::pi * k2 / static_cast<double>(n);
        w[k] = {std::cos(ang), std::sin(ang)};
    }
    cvec a(m), b(m);
    for (std::size_t k = 0; k < n; ++k) a[k] = x[k] * w[k];
    b[0] = std::conj(w[0]);
    for (std::size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(w[k]);
    radix2(a, false);
    radix2(b, false);
    for (std::size_t k = 0; k < m; ++k) a[k] *= b[k];
    radix2(a, true);
    cvec X(n);
    for (std::size_t k = 0; k < n; ++k) X[k] = a[k] / static_cast<double>(m) * w[k];
    return X;
}
} // namespace

cvec dft(const cvec& x, bool inverse) {
    if (x.empty()) throw std::invalid_argument("dft: empty input");
    cvec X;
    if (power_of_two(x.size())) {
        X = x;
        radix2(X, inverse);
    } else {
        X = bluestein(x, inverse);
    }
    if (inverse)
        for (auto& v : X) v /= static_cast<double>(x.size());
    return X;
}

cvec dft_real(const std::vector<double>& x) {
    cvec c(x.begin(), x.end());
    return dft(c, false);
}

std::vector<double> idft_real(const cvec& X) {
    const cvec x = dft(X, true);
    std::vector<double> r(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i].real();
    return r;
}

} // namespace trackdyn::geometry
