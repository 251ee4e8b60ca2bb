#pragma once
// Seeded random profiles from a PSD, and the spectral estimate (Welch) of any profile, in the same
// units as geometry/spectra.hpp: Omega [rad/m], one-sided S [m^2/(rad/m)].
#include "geometry/profile.hpp"
#include "geometry/spectra.hpp"

#include <cstdint>
#include <vector>

namespace trackdyn::geometry {

struct SynthesisOptions {
    double length = 2000;    // [m] of profile; also its period (the profile repeats after it)
    double step = 0.1;       // [m] sample spacing
    double lambda_min = 1;   // [m] shortest wavelength, >= 2 step (Nyquist)
    double lambda_max = 150; // [m] longest wavelength, <= length
    std::uint64_t seed = 1;
};

struct Synthesis {
    Profile profile;          // x = 0, step, ..., length - step; z [m] positive down, mean 0
    double variance_band = 0; // [m^2] integral of S over the band (quadrature)
    double variance_sum = 0;  // [m^2] sum of S dOmega over the components: the profile's exact
                              // variance over one period
    int components = 0;
    double period = 0; // [m]
};

// Shinozuka & Jan (1972): z(x) = sum_j sqrt(2 S(Omega_j) dOmega) cos(Omega_j x + phi_j), with
// Omega_j = j dOmega, dOmega = 2 pi / length, every j whose wavelength lies in
// [lambda_min, lambda_max], summed exactly by one inverse DFT. Phases phi_j = 2 pi u_j with
// u_j = (top 53 bits of the j-th std::mt19937_64(seed) output) / 2^53, drawn in order of
// increasing j: the same seed gives the same profile on every machine (the engine's output is
// fixed by the C++ standard; no std::uniform_real_distribution, whose output is not).
// Throws std::invalid_argument naming the values when the band is not resolved: lambda_min <
// 2 step, lambda_max > length, lambda_min >= lambda_max, or fewer than 8 components in the band.
Synthesis synthesise(const Spectrum& s, const SynthesisOptions& o);

enum class Window { Hann, Rectangular };

struct WelchOptions {
    double segment = 200; // [m] segment length (rounded to whole samples)
    double overlap = 0.5; // fraction in [0, 0.95]
    Window window = Window::Hann;
};

struct WelchEstimate {
    std::vector<double> omega; // [rad/m], k dOmega for k = 1 .. M/2
    std::vector<double> S;     // [m^2/(rad/m)] one-sided
    int segments = 0;
    double dof = 0; // equivalent degrees of freedom of each bin (chi-square), Welch (1967)
};

// Welch's averaged, windowed periodogram of a uniformly sampled profile; each segment has its own
// mean and trend removed. The window's power is normalised out, so that sum S dOmega equals the
// variance. Throws std::invalid_argument when the profile is not uniform or shorter than one
// segment, or the segment has fewer than 16 samples.
WelchEstimate welch(const Profile& p, const WelchOptions& o);

} // namespace trackdyn::geometry
