#pragma once
// Statistics of the loads under a stationary random irregularity in the frequency domain (the
// PSD method, docs/statistics.md): the wheel-track system linearised at its static state (Hertz
// spring at the static load, k_H = 3/2 C_H^(2/3) P0^(1/3)), the track's receptance from harmonic
// solves of the finite-element track of a run (no hysteretic loss factors: the time-domain run
// has none), the vehicle's own receptance at its wheels, and the direct PSD integral
//   sigma_X^2 = int |H_X(f)|^2 S_z(f) df,   S_z(f) = 2 pi S(2 pi f / v) / v   [m^2/Hz],
// S(Omega) the one-sided spatial PSD of geometry/spectra.hpp [m^2/(rad/m)], over the case's band
// f = v / lambda_max .. v / lambda_min. The expected maximum over a run of duration T follows
// from Rice's zero up-crossing rate and Davenport's peak factor. Units SI.
#include "geometry/spectra.hpp"
#include "input/case.hpp"

#include <complex>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace trackdyn::study {

// Spectral moments of a stationary response: m0 its variance [u^2], m1 the first moment in
// angular frequency, int w S df [u^2/s], m2 the variance of its time derivative [u^2/s^2].
struct SpectralMoments {
    double m0 = 0, m1 = 0, m2 = 0;
};

// The temporal one-sided PSD [m^2/Hz] that a wheel at speed v [m/s] sees at f [Hz] on a profile
// of spatial PSD s: 2 pi S(2 pi f / v) / v.
double irregularity_psd_hz(const geometry::Spectrum& s, double v, double f);

// Frequencies [Hz] of the band lambda_min..lambda_max [m] at speed v [m/s]: from v / lambda_max to
// v / lambda_min inclusive, `per_decade` (>= 10) points per decade, logarithmically spaced.
std::vector<double> band_frequencies(double v, double lambda_min, double lambda_max,
                                     int per_decade);

// m0 and m2 of a response whose transfer per metre of irregularity is h2[k] = |H(f[k])|^2 at the
// increasing frequencies f [Hz] (the whole band): the trapezoidal rule in ln f.
SpectralMoments response_moments(std::span<const double> f, std::span<const double> h2,
                                 const geometry::Spectrum& s, double v);

// Rice: the mean rate of zero up-crossings of a stationary Gaussian process, sqrt(m2/m0)/(2 pi)
// [1/s].
double zero_crossing_rate(const SpectralMoments& m);

// Vanmarcke's bandwidth parameter q = sqrt(1 - m1^2 / (m0 m2)): 0 for a single frequency, near 1
// for a broad band (0 when m0 or m2 is 0).
double vanmarcke_bandwidth(const SpectralMoments& m);

// The largest value of a stationary Gaussian process over a duration with N = nu0 T expected
// up-crossings (N > 1), in standard deviations above the mean, under Davenport's Poisson
// up-crossing assumption, P(max < mean + eta sigma) = exp(-N exp(-eta^2 / 2)):
//   mean peak factor  sqrt(2 ln N) + gamma / sqrt(2 ln N),
//   its std           pi / (sqrt 6 sqrt(2 ln N)),
//   quantile p        sqrt(2 ln(N / -ln p))  (NaN where N < -ln p).
struct PeakFactor {
    double mean = 0, std = 0;
};
PeakFactor davenport_peak_factor(double N);
double davenport_quantile(double N, double p);

// A periodic signal plus a zero-mean Gaussian process whose spectral moments vary with the phase:
// X(t) = p(t) + G(t), sampled at equally spaced phases of one period. At each phase: the periodic
// part's value and rate of change, the Gaussian part's standard deviation and that of its
// derivative. Units: those of X, per second for the rates.
struct PeriodicGaussian {
    std::vector<double> mean, mean_rate, sigma, sigma_rate;
};

// Rice's mean rate of up-crossings of level u by X = p + G [1/s], averaged over the phase
// (Rice 1945, for a Gaussian process with a time-varying mean; G and its derivative taken as
// independent at each instant, exact for a stationary G):
//   nu(u) = < phi((u - p) / s0) / s0 * s1 psi(p' / s1) >,  psi(x) = phi(x) + x Phi(x),
// with phi and Phi the standard normal density and distribution. With p = 0 and s0, s1 constant
// it is Rice's nu0 exp(-u^2 / (2 s0^2)).
double upcrossing_rate(const PeriodicGaussian& g, double u);

// The distribution of the largest value of X over a duration T [s] under the Poisson up-crossing
// assumption, P(max < u) = exp(-T nu(u)), tabulated on a grid of u and integrated numerically
// for its mean and standard deviation. Without the periodic part it is Davenport's distribution
// exp(-N exp(-eta^2 / 2)), whose mean and std davenport_peak_factor gives asymptotically.
struct ExtremeDistribution {
    std::vector<double> u, cdf; // increasing u, P(max < u)
    double mean = 0, std = 0;
    double quantile(double p) const; // NaN outside the tabulated range
};
ExtremeDistribution maximum_distribution(const PeriodicGaussian& g, double T);

// The record's own level. Over a record of duration T a stationary process's mean square is
// itself random: its variance relative to the squared mean is, for a Gaussian process,
// 1 / (B_e T) with B_e = (int S df)^2 / int S^2 df the equivalent statistical bandwidth (Bendat &
// Piersol, "Random Data"). The profile generator (geometry/synthesis.hpp) sums waves of fixed
// amplitude and random phase spaced df_c = 1 / period in frequency: the pairs of waves closer
// than about 1 / T beat within the record, a wave alone adds nothing, so the relative variance
// is (1 / T - df_c) / B_e (S smooth on the scale 1 / T; 0 when the record is one whole period).
// s [unit^2/Hz] the response's one-sided PSD at the increasing frequencies f [Hz]; df_c = 0 for
// Rayleigh amplitudes (a Gaussian process). This spread is part of the process: the
// distribution of the maximum over the record (maximum_distribution) already holds it.
double equivalent_bandwidth(std::span<const double> f, std::span<const double> s);
double record_mean_square_variance(double B_e, double T, double df_c);

// One load of the PSD method: its static value, the standard deviation of its fluctuation, and
// the distribution of its largest value over the run (or the smallest, for contact_force_min_N).
struct PsdLoad {
    std::string metric;              // the key in a run's summary.json (docs/outputs.md)
    double static_value = 0;         // the linearisation point [unit]
    double sigma = 0;                // std of the instantaneous value, averaged over a bay [unit]
    double sigma_sleeper = 0;        // ... with the wheel over a sleeper
    double sigma_midspan = 0;        // ... with the wheel at midspan
    double nu0 = 0;                  // zero up-crossing rate [1/s]
    double q = 0;                    // Vanmarcke's bandwidth parameter of the fluctuation
    double peaks = 0;                // N = nu0 T
    double periodic_min = 0;         // the sleeper-passing response over a bay (smooth track):
    double periodic_max = 0;         // its range [unit] (both static_value without one)
    double extreme_mean = 0;         // expected largest (smallest for a minimum) value over the run
    double extreme_std = 0;          // its standard deviation
    double bandwidth = 0;            // B_e of the fluctuation's PSD [Hz]
    double record_sigma_cv = 0;      // spread of a run's own sigma from run to run (relative)
    double sign = 1;                 // +1: a maximum, -1: a minimum
    ExtremeDistribution extreme;     // the distribution of the largest value of sign * X
    double quantile(double p) const; // quantile p of the extreme value
};

struct PsdStatistics {
    double speed = 0;              // [m/s]
    double duration = 0;           // the run's recorded duration T [s]
    double f_min = 0, f_max = 0;   // the band at this speed [Hz]
    double irregularity_sigma = 0; // std of the profile over the band [m]
    int wheels = 0;                // wheels in contact (moving forces carry no irregularity)
    std::vector<double> k_hertz;   // linearised contact stiffness per contact wheel [N/m]
    std::vector<PsdLoad> loads;    // one per metric, in the order of psd_metrics()
    bool periodic = false;         // the sleeper-passing response was included
    double periodic_run_s = 0;     // the smooth-track run's duration [s of travel]
    std::vector<std::string> warnings;
    double seconds = 0; // computing time
};

// The metrics the PSD method predicts (a subset of the sweep's Monte Carlo metrics).
const std::vector<std::string>& psd_metrics();

// The PSD statistics of a run case (vehicle.speed, an irregularity.spectrum other than none):
// throws CaseError naming the key when the case cannot be linearised (no spectrum, no wheel in
// contact). Warns (PsdStatistics::warnings) when the static contact force minus 3 sigma is below
// zero: the contact would be lost and the linear model does not hold.
// sleeper_passing = false leaves out the smooth-track run (the extreme values are then those of
// the random part about the static value; sigma is the same).
PsdStatistics psd_statistics(const input::Case& c, bool sleeper_passing = true);

// The summary.json object of psd_statistics.
nlohmann::json psd_summary(const PsdStatistics& s);

} // namespace trackdyn::study
