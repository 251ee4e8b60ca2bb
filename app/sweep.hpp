#pragma once
// `trackdyn sweep`: one case run over a full factorial of varied keys (docs/sweep.md).
// This header holds the pure parts, testable without running anything: the --vary grammar, the
// factorial, and the Monte Carlo statistics. The command itself is in app/sweep_command.cpp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace trackdyn::app::sweep {

// One `--vary KEY=VALUES` option, expanded.
struct Vary {
    std::string key;                // a schema key
    std::string option;             // "--vary KEY=VALUES" as given (for messages and origins)
    std::vector<std::string> texts; // the values as handed to CaseValues::set, in order
    // The values as numbers for tables and charts: in `display_unit` when every value was written
    // with that same unit suffix (or none), else in SI. Empty for a Choice key.
    std::vector<double> display;
    std::string display_unit; // "kN/mm", "km/h", or the schema's SI unit
    bool seeds = false;       // a `seeds:A..B` range: the Monte Carlo ensemble
};

// Parses KEY=VALUES where VALUES is
//   a list                 `20kN/mm,60kN/mm`          (any key but a List key)
//   a linear range         `lin:A:B:N`                 (Number keys; A, B with units; N >= 2)
//   a logarithmic range    `log:A:B:N`                 (Number keys; A, B > 0 with units; N >= 2)
//   a seed range           `seeds:A..B`                (Integer keys; 0 <= A <= B)
// Every value is validated against the schema (range, unit). Throws std::invalid_argument
// naming the option, the offending part and what was expected (an unknown key gets the nearest
// key as a suggestion).
Vary parse_vary(const std::string& option);

// The full factorial: every combination, the first --vary varying slowest. Each row holds one
// index into each Vary's values.
std::vector<std::vector<std::size_t>> factorial(const std::vector<Vary>& v);

// 64-bit FNV-1a of a text (case identity for resuming: the same case text, the same hash on
// every machine).
std::uint64_t fnv1a(const std::string& text);

// ---- Monte Carlo statistics -------------------------------------------------------------------
// Sample statistics of an ensemble x_1..x_n of one metric. Standard errors are the large-sample
// ones for a normal population (the classical formulas; the design value mean + t std is used as
// if the metric were normal, which is also what t = 3 <-> 99.87 % means):
//   se(mean) = s / sqrt(n), se(s) = s / sqrt(2 (n - 1)),
//   se(mean + t s) = s sqrt(1/n + t^2 / (2 (n - 1)))  (mean and s independent for a normal),
//   se(q_p) = s sqrt(p (1 - p) / n) / phi(z_p)        (asymptotic quantile variance
//                                                      p (1 - p) / (n f(q_p)^2), f normal).
struct Moments {
    std::size_t n = 0;
    double mean = 0, std = 0; // std with the n - 1 divisor (0 for n = 1)
    double se_mean = 0, se_std = 0;
};
// Throws std::invalid_argument on an empty sample. Two-pass (mean, then squares about it).
Moments moments(const std::vector<double>& x);
double mean_plus_t(const Moments& m, double t);
double mean_plus_t_se(const Moments& m, double t); // 0 when n < 2
// The p-quantile (0 <= p <= 1) by linear interpolation between order statistics (Hyndman & Fan
// type 7, the default of R and NumPy). Throws std::invalid_argument on an empty sample or p
// outside [0, 1].
double percentile(std::vector<double> x, double p);
double percentile_se(const Moments& m, double p); // normal approximation above; 0 when n < 2
// The standard normal quantile z_p (Acklam's rational approximation refined by one Halley step,
// relative error below 1e-12); p in (0, 1).
double normal_quantile(double p);
// Whether an ensemble of n resolves the p-quantile: at least 5 samples expected beyond it on
// each side (n min(p, 1 - p) >= 5), below which the estimate is essentially the extreme sample.
bool percentile_resolved(std::size_t n, double p);
// The smallest n that resolves p.
std::size_t percentile_min_n(double p);

} // namespace trackdyn::app::sweep
