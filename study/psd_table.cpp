// The PSD method over a factorial of varied keys (study/psd_table.hpp).
#include "study/psd_table.hpp"

#include "input/case.hpp"

#include <sstream>

namespace trackdyn::study {

using sweep::csv_field;
using sweep::num;
using sweep::short_num;

PsdSweep psd_sweep(const input::CaseValues& base, const std::vector<input::Vary>& varies) {
    PsdSweep s;
    // The seed is not a parameter of the PSD method (it is the ensemble's limit).
    for (const auto& x : varies)
        if (x.seeds)
            s.notes.push_back("--method psd: " + x.option +
                              " is not used (the PSD method gives the statistics of all seeds "
                              "at once)");
        else
            s.varies.push_back(x);
    s.cases = sweep::factorial_cases(base, s.varies);
    s.stats.resize(s.cases.size());
    for (std::size_t i = 0; i < s.cases.size(); ++i) {
        auto& c = s.cases[i];
        try {
            s.stats[i] = psd_statistics(input::to_case(c.cv));
            c.done = true;
        } catch (const std::exception& e) {
            c.failed = true;
            c.error = e.what();
            ++s.failed;
            continue;
        }
        for (const auto& w : s.stats[i].warnings)
            s.warnings.push_back(sweep::params_text(s.varies, c) + ": " + w);
    }
    return s;
}

std::string psd_statistics_csv(const std::vector<input::Vary>& v,
                               const std::vector<sweep::Case>& cases,
                               const std::vector<PsdStatistics>& stats,
                               const std::vector<double>& pcts) {
    std::ostringstream o;
    for (const auto& x : v) o << x.key << ",";
    o << "metric,n,mean,se_mean,std,se_std";
    for (int t = 1; t <= 3; ++t) o << ",mean+" << t << "std,se_mean+" << t << "std";
    for (double p : pcts) o << ",p" << short_num(100 * p) << ",se_p" << short_num(100 * p);
    o << "\n";
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (cases[i].failed) continue;
        for (const auto& L : stats[i].loads) {
            for (std::size_t k = 0; k < v.size(); ++k)
                o << csv_field(v[k].texts[cases[i].idx[k]]) << ",";
            // No ensemble: n = 0 and every standard error 0 (the PSD result is exact for the
            // linear model).
            o << L.metric << ",0," << num(L.extreme_mean) << ",0," << num(L.extreme_std) << ",0";
            for (int t = 1; t <= 3; ++t)
                o << "," << num(L.extreme_mean + t * L.extreme_std) << ",0";
            for (double p : pcts) o << "," << num(L.quantile(p)) << ",0";
            o << "\n";
        }
    }
    return o.str();
}

std::string psd_table_csv(const std::vector<input::Vary>& v, const std::vector<sweep::Case>& cases,
                          const std::vector<PsdStatistics>& stats) {
    std::ostringstream o;
    for (const auto& x : v) o << x.key << ",";
    o << "metric,static,sigma,sigma_sleeper,sigma_midspan,zero_crossing_rate_per_s,peaks,"
         "periodic_min,periodic_max,extreme_mean,extreme_std,bandwidth_Hz,record_sigma_cv,"
         "bandwidth_q\n";
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (cases[i].failed) continue;
        for (const auto& L : stats[i].loads) {
            for (std::size_t k = 0; k < v.size(); ++k)
                o << csv_field(v[k].texts[cases[i].idx[k]]) << ",";
            o << L.metric << "," << num(L.static_value) << "," << num(L.sigma) << ","
              << num(L.sigma_sleeper) << "," << num(L.sigma_midspan) << "," << num(L.nu0) << ","
              << num(L.peaks) << "," << num(L.periodic_min) << "," << num(L.periodic_max) << ","
              << num(L.extreme_mean) << "," << num(L.extreme_std) << "," << num(L.bandwidth) << ","
              << num(L.record_sigma_cv) << "," << num(L.q) << "\n";
        }
    }
    return o.str();
}

} // namespace trackdyn::study
