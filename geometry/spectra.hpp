#pragma once
// One-sided power spectral densities of vertical track profile (longitudinal level).
//
// Units everywhere in this header: wavenumber Omega [rad/m] (= 2 pi / wavelength), one-sided
// S(Omega) [m^2/(rad/m)], so that the variance is sigma^2 = integral of S dOmega over Omega > 0.
// Bands are given by WAVELENGTHS in metres (lambda_min < lambda_max), never by wavenumbers, so
// that a band of "2 mm to 0.5 m" cannot happen by confusing rad/m with metres.
// Per cycle/m: S_n(f) = 2 pi S(2 pi f); in time at speed V: S_omega = S / V.
#include <string>
#include <vector>

namespace trackdyn::geometry {

enum class SpectrumKind { FRA, German, Chinese, Table };

struct Spectrum {
    SpectrumKind kind = SpectrumKind::German;
    std::string name; // "fra1".."fra6", "german-low", "german-high", "chinese", "table"
    int fra_class = 0;
    double A = 0; // FRA: A_v [cm^2 rad/m]; German: A_v [m rad]
    // Table: wavenumber [rad/m] strictly increasing and S [m^2/(rad/m)] > 0, log-log
    // interpolation between points, zero outside.
    std::vector<double> table_omega, table_S;
};

// The names accepted by spectrum_by_name, comma separated (for messages and --help).
std::string spectrum_names();
// Throws std::invalid_argument "unknown spectrum 'x' (known: ...)".
Spectrum spectrum_by_name(const std::string& name);
// A tabulated PSD; throws std::invalid_argument on fewer than 2 points, non-increasing Omega or
// S <= 0.
Spectrum spectrum_table(std::vector<double> omega, std::vector<double> S);

// S(Omega) [m^2/(rad/m)] for Omega > 0.
double psd(const Spectrum& s, double omega);

// Variance [m^2] of the band lambda_min..lambda_max [m] by adaptive Gauss-Kronrod-free quadrature:
// composite 8-point Gauss-Legendre on a logarithmic grid of 400 panels in Omega (the spectra span
// decades), relative accuracy better than 1e-9 for the smooth standard spectra; panels are split at
// the Chinese spectrum's breakpoints and the table's points so that kinks fall on panel edges.
double band_variance(const Spectrum& s, double lambda_min, double lambda_max);

// The Chinese spectrum's validity range: wavelengths 2..200 m (TB/T 3352-2014); others are
// defined for every Omega > 0 (the table: its own range).
struct Validity {
    double lambda_min, lambda_max; // [m]; 0 and +inf when unbounded
};
Validity validity(const Spectrum& s);

// Breakpoints of the Chinese spectrum in spatial frequency f [1/m] and its piecewise constants
// S_n(f) = A_i / f^n_i [mm^2/(1/m)] (exposed for tests and docs).
struct PowerLawPiece {
    double f_lo, f_hi, A, n;
};
const std::vector<PowerLawPiece>& chinese_vertical_pieces();

} // namespace trackdyn::geometry
