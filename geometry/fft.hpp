#pragma once
// A small discrete Fourier transform of any length: iterative radix-2 for powers of two,
// Bluestein's chirp-z algorithm (through radix-2 transforms) for every other length, so O(n log n)
// always. No FFT library is installed on the build machines; this one is tested against the
// O(n^2) definition.
//
// Convention: X_k = sum_n x_n exp(-2 pi i k n / N) (forward); inverse with the + sign and 1/N.
#include <complex>
#include <vector>

namespace trackdyn::geometry {

using cvec = std::vector<std::complex<double>>;

// Forward transform (inverse = true: the inverse, including the 1/N). Any length >= 1.
cvec dft(const cvec& x, bool inverse = false);
// Forward transform of real data.
cvec dft_real(const std::vector<double>& x);
// Real part of the inverse transform (for spectra with Hermitian symmetry).
std::vector<double> idft_real(const cvec& X);

} // namespace trackdyn::geometry
