// The PSD method (study/psd_stats.hpp, docs/statistics.md): the spectral integral against the
// closed-form variance of a mass on a spring and dashpot under white-noise base acceleration
// (docs/theory.md, "Random vibration of a single mass"), Davenport's peak factor against a
// numerical integral of its own distribution, and the whole linearised wheel-track model against
// time-domain runs of the same case at a small irregularity.
#include "geometry/spectra.hpp"
#include "input/case.hpp"
#include "study/psd_stats.hpp"
#include "study/run.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

using namespace trackdyn;

namespace {
constexpr double pi = std::numbers::pi;
using cplx = std::complex<double>;

// cases/sweep_montecarlo.ini with "key=value" overrides.
input::Case mc_case(std::vector<std::string> sets) {
    return input::to_case(input::CaseValues::load(
        std::string(TRACKDYN_SOURCE_DIR) + "/cases/sweep_montecarlo.ini", sets));
}
} // namespace

TEST_CASE("psd: a mass on a spring and dashpot under white-noise base acceleration",
          "[study][psd]") {
    // m w'' + c w' + k w = -m r'' (w = spring deflection, r = base, here the irregularity under a
    // wheel at speed v). A spatial PSD S = A Omega^-4 makes r'' white in time: its one-sided PSD
    // per rad/s is A v^3, two-sided S0 = A v^3 / 2. Crandall & Mark: sigma_w^2 = pi S0 / (2 zeta
    // wn^3), sigma_w'^2 = pi S0 / (2 zeta wn); the force F = k w + c w' (w, w' uncorrelated).
    const double m = 1000, k = 1e8, zeta = 0.1, v = 50;
    const double wn = std::sqrt(k / m), c = 2 * zeta * std::sqrt(k * m), A = 1e-6;
    // A power law is exact under the table's log-log interpolation.
    const auto S = geometry::spectrum_table({1e-6, 1e6}, {A * 1e24, A * 1e-24});
    // Band: 1e-3 .. 1e3 wn, so the tails left out are 1.3e-4 (below: F -> -m r'') and 2.5e-6
    // (above: F -> c r') of the force variance, from the asymptotes.
    const double fn = wn / (2 * pi);
    const auto f = study::band_frequencies(v, v / (1e3 * fn), v / (1e-3 * fn), 200);
    std::vector<double> hF(f.size()), hw(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double w = 2 * pi * f[i];
        const cplx W = m * w * w / cplx(k - m * w * w, w * c); // spring deflection per r
        hw[i] = std::norm(W);
        hF[i] = std::norm(cplx(k, w * c) * W);
    }
    const double S0 = A * v * v * v / 2;
    const double var_w = pi * S0 / (2 * zeta * wn * wn * wn), var_wd = pi * S0 / (2 * zeta * wn);
    const double var_F = k * k * var_w + c * c * var_wd;
    const auto mF = study::response_moments(f, hF, S, v);
    const auto mw = study::response_moments(f, hw, S, v);
    CHECK(mF.m0 == Approx(var_F).epsilon(5e-4)); // the tails above (1.3e-4) and the quadrature
    CHECK(mw.m0 == Approx(var_w).epsilon(5e-4)); // same band, same tails
    // Rice: the relative displacement of a white-noise-driven oscillator crosses zero at wn / 2pi.
    CHECK(study::zero_crossing_rate(mw) == Approx(fn).epsilon(1e-3)); // tails of m0 and m2
    // A wrong temporal conversion (S(Omega) instead of S(2 pi f / v) 2 pi / v) would be off by
    // a factor v / (2 pi) or its square: the check above would fail.
}

TEST_CASE("psd: Davenport's peak factor is the mean and std of its extreme-value distribution",
          "[study][psd]") {
    // P(eta_max < y) = exp(-N exp(-y^2/2)): mean and std by direct numerical integration of the
    // density (Simpson, fine grid), against the asymptotic formulas. Davenport's formulas are the
    // leading terms in 1 / ln N: the difference shrinks as N grows.
    for (double N : {50.0, 500.0, 5000.0}) {
        const int n = 200000;
        const double y0 = 0, y1 = 8, h = (y1 - y0) / n;
        double s0 = 0, s1 = 0, s2 = 0;
        for (int i = 0; i <= n; ++i) {
            const double y = y0 + i * h;
            const double pdf = N * y * std::exp(-y * y / 2) * std::exp(-N * std::exp(-y * y / 2));
            const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            s0 += wgt * pdf;
            s1 += wgt * pdf * y;
            s2 += wgt * pdf * y * y;
        }
        const double mean = s1 / s0, sd = std::sqrt(s2 / s0 - mean * mean);
        const auto pf = study::davenport_peak_factor(N);
        INFO("N = " << N);
        // Leading-order asymptotics: 3 % in the mean at N = 50, better beyond (measured 1.6 %,
        // 0.7 %, 0.4 %); the std converges more slowly (measured 9 %, 6 %, 4.5 %).
        CHECK(pf.mean == Approx(mean).epsilon(0.03));
        CHECK(pf.std == Approx(sd).epsilon(0.12));
        // The quantile inverts the distribution exactly.
        const double q = study::davenport_quantile(N, 0.9);
        CHECK(std::exp(-N * std::exp(-q * q / 2)) == Approx(0.9).epsilon(1e-12));
    }
}

TEST_CASE("psd: the extreme value of a stationary Gaussian process is Davenport's distribution",
          "[study][psd]") {
    // Without a periodic part, P(max < u) = exp(-N exp(-u^2 / (2 sigma^2))) (Rice's rate): the
    // tabulated distribution's mean and std against a direct Simpson integral of that density.
    for (double N : {20.0, 200.0}) {
        const double sigma = 3, s1 = 2 * pi * 40 * sigma, T = N / 40; // nu0 = 40 Hz
        study::PeriodicGaussian g{{0.0}, {0.0}, {sigma}, {s1}};
        CHECK(study::upcrossing_rate(g, 0) == Approx(40).epsilon(1e-12));
        const auto d = study::maximum_distribution(g, T);
        const int n = 200000;
        const double h = 10.0 / n;
        double q0 = 0, q1 = 0, q2 = 0;
        for (int i = 0; i <= n; ++i) {
            const double y = i * h;
            const double pdf = N * y * std::exp(-y * y / 2) * std::exp(-N * std::exp(-y * y / 2));
            const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            q0 += wgt * pdf;
            q1 += wgt * pdf * y;
            q2 += wgt * pdf * y * y;
        }
        const double mean = q1 / q0, sd = std::sqrt(q2 / q0 - mean * mean);
        INFO("N = " << N);
        // The table's trapezoidal rule on steps of 0.025 sigma: 1e-3 of the mean, 1 % of the std.
        CHECK(d.mean / sigma == Approx(mean).epsilon(1e-3));
        CHECK(d.std / sigma == Approx(sd).epsilon(1e-2));
        // The quantile inverts exp(-N exp(-eta^2 / 2)) (linear interpolation in the table).
        const double eta = study::davenport_quantile(N, 0.9);
        CHECK(d.quantile(0.9) / sigma == Approx(eta).epsilon(1e-3));
    }
}

TEST_CASE("psd: the extreme value of a periodic signal plus Gaussian noise against a simulation",
          "[study][psd]") {
    // X(t) = A cos(2 pi fp t) + G(t), G a sum of 100 cosines of equal amplitude between 20 and
    // 60 Hz with seeded random phases (unit variance), over T = 2 s: the largest value of each of
    // 400 realisations (sampled at 2.4 kHz, 40 points per period of the fastest component)
    // against maximum_distribution with the phase-conditioned Rice rate.
    const double A = 1.5, fp = 7, T = 2, dt = 1 / 2400.0;
    const int M = 100, R = 400, K = 64;
    std::vector<double> fj(M);
    double m2 = 0;
    for (int j = 0; j < M; ++j) {
        fj[static_cast<std::size_t>(j)] = 20 + 40 * (j + 0.5) / M;
        m2 += std::pow(2 * pi * fj[static_cast<std::size_t>(j)], 2) / M; // a_j^2 / 2 = 1 / M
    }
    std::mt19937_64 rng(7);
    std::vector<double> maxima;
    const auto steps = static_cast<int>(T / dt);
    for (int r = 0; r < R; ++r) {
        std::vector<cplx> z(M), rot(M);
        for (int j = 0; j < M; ++j) {
            const double ph = 2 * pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
            z[static_cast<std::size_t>(j)] = std::polar(std::sqrt(2.0 / M), ph);
            rot[static_cast<std::size_t>(j)] =
                std::polar(1.0, 2 * pi * fj[static_cast<std::size_t>(j)] * dt);
        }
        double mx = -1e300;
        for (int k = 0; k <= steps; ++k) {
            double x = A * std::cos(2 * pi * fp * k * dt);
            for (int j = 0; j < M; ++j) {
                x += z[static_cast<std::size_t>(j)].real();
                z[static_cast<std::size_t>(j)] *= rot[static_cast<std::size_t>(j)];
            }
            mx = std::max(mx, x);
        }
        maxima.push_back(mx);
    }
    double mean = 0, var = 0;
    for (double x : maxima) mean += x / R;
    for (double x : maxima) var += (x - mean) * (x - mean) / (R - 1);
    const double sd = std::sqrt(var), se = sd / std::sqrt(R);
    study::PeriodicGaussian g;
    for (int k = 0; k < K; ++k) {
        const double ph = 2 * pi * k / K;
        g.mean.push_back(A * std::cos(ph));
        g.mean_rate.push_back(-A * 2 * pi * fp * std::sin(ph));
        g.sigma.push_back(1);
        g.sigma_rate.push_back(std::sqrt(m2));
    }
    const auto d = study::maximum_distribution(g, T);
    // Without the periodic part the same noise would peak about 1.5 lower: the check can fail.
    const auto d0 = study::maximum_distribution({{0.0}, {0.0}, {1.0}, {std::sqrt(m2)}}, T);
    INFO("simulated mean " << mean << " +- " << se << ", std " << sd << "; predicted " << d.mean
                           << ", " << d.std << "; without the periodic part " << d0.mean);
    // The Poisson up-crossing assumption and the 2.4 kHz sampling (which misses the top of a peak
    // by up to 0.3 % of the variance's square root) add a bias of their own: three standard
    // errors of the simulated mean plus 1 % of it.
    CHECK(std::abs(d.mean - mean) < 3 * se + 0.01 * mean);
    // The std of a sample maximum: its standard error is about sd / sqrt(2 (R - 1)), 3.5 %; 15 %
    // allows for the Poisson assumption.
    CHECK(d.std == Approx(sd).epsilon(0.15));
    CHECK(d.mean - d0.mean > 0.5);
    const double p90 = d.quantile(0.9);
    double below = 0;
    for (double x : maxima) below += x < p90 ? 1.0 / R : 0.0;
    // The share of simulated maxima below the 90 % quantile: binomial standard error 1.5 %.
    CHECK(below == Approx(0.9).margin(0.05));
}

TEST_CASE("psd: the linearised wheel-track model against time-domain runs at a small irregularity",
          "[study][psd]") {
    // The Monte Carlo case on a short run: F(t) at irregularity.scale = s minus F(t) on the
    // smooth track (the sleeper-passing response cancels; what is left is linear in s while the
    // contact stays far from lost), its variance over the run averaged over seeds, against the
    // PSD method's bay-averaged sigma^2.
    const double s = 0.1;
    const std::vector<std::string> base{"vehicle.speed=200km/h"};
    auto with = [&](std::vector<std::string> more) {
        more.insert(more.begin(), base.begin(), base.end());
        return mc_case(more);
    };
    const auto smooth = study::run_dynamic(with({"irregularity.scale=0"}));
    REQUIRE(!smooth.partial);
    const auto col = static_cast<std::size_t>(smooth.force_column[0]);
    const int seeds = 20;
    std::vector<double> var;
    for (int seed = 1; seed <= seeds; ++seed) {
        const auto r = study::run_dynamic(with({"irregularity.scale=" + std::to_string(s),
                                                "irregularity.seed=" + std::to_string(seed)}));
        REQUIRE(!r.partial);
        REQUIRE(r.series.size() == smooth.series.size());
        double s1 = 0, s2 = 0;
        std::size_t n = 0;
        for (std::size_t k = r.series.size() / 10; k < r.series.size(); ++k) {
            const double d = r.series[k][col] - smooth.series[k][col];
            s1 += d;
            s2 += d * d;
            ++n;
        }
        const double mean = s1 / static_cast<double>(n);
        var.push_back(s2 / static_cast<double>(n) - mean * mean);
    }
    double vm = 0, vs = 0;
    for (double x : var) vm += x / seeds;
    for (double x : var) vs += (x - vm) * (x - vm) / (seeds - 1);
    const double se = std::sqrt(vs / seeds);
    const auto p = study::psd_statistics(with({"irregularity.scale=" + std::to_string(s)}));
    const double var_psd = p.loads.front().sigma * p.loads.front().sigma;
    INFO("time domain " << vm << " +- " << se << " N^2, PSD " << var_psd << " N^2");
    // Three standard errors of the seed mean (5 % of the variance with 20 seeds of 25 m): the
    // systematic parts, what a 25 m run leaves out of the waves up to 80 m and the stationary
    // receptance standing in for the moving one, are smaller (measured 4 %, inside one error).
    CHECK(std::abs(vm - var_psd) < 3 * se);
    for (const auto& w : p.warnings) UNSCOPED_INFO(w);
    CHECK(p.warnings.empty());
}

TEST_CASE("psd: the sleeper-passing part against a full smooth-track run", "[study][psd]") {
    // The PSD method's short smooth-track run (ten bays of approach, one recorded) against a
    // run of the Monte Carlo case on the smooth track with twenty bays of approach and twenty
    // after: the range of the contact force and the largest rail-seat force of sleepers 0 to 19
    // while the front wheel crosses them.
    std::string sleepers = "0";
    for (int j = 1; j < 20; ++j) sleepers += "," + std::to_string(j);
    for (const char* v : {"vehicle.speed=100km/h", "vehicle.speed=300km/h"}) {
        const auto smooth =
            study::run_dynamic(mc_case({v, "irregularity.scale=0", "run.before=12m",
                                        "run.after=12m", "output.sleepers=" + sleepers}));
        REQUIRE(!smooth.partial);
        const auto col = static_cast<std::size_t>(smooth.force_column[0]);
        double fmax = -1e300, fmin = 1e300, seat_max = -1e300;
        for (const auto& row : smooth.series) {
            if (!(row[1] >= 0 && row[1] < 11.4)) continue; // x_front_m over sleepers 0 to 19
            fmax = std::max(fmax, row[col]);
            fmin = std::min(fmin, row[col]);
            for (std::size_t k = 0; k < smooth.columns.size(); ++k)
                if (smooth.columns[k].rfind("rail_seat_force_s", 0) == 0)
                    seat_max = std::max(seat_max, row[k]);
        }
        const auto p = study::psd_statistics(mc_case({v}));
        REQUIRE(p.periodic);
        const auto& F = p.loads[0];
        const auto& seat = p.loads[3];
        REQUIRE(seat.metric == "rail_seat_force_max_N");
        INFO(v << ": contact " << F.periodic_min << ".." << F.periodic_max << " N against " << fmin
               << ".." << fmax << " N; seat " << seat.periodic_max << " N against " << seat_max
               << " N");
        // The long run's start has decayed over twenty bays; the short run's residue after ten
        // is what the tolerance allows: 0.2 % of the wheel load.
        const double tol = 2e-3 * 112.5e3;
        CHECK(std::abs(F.periodic_max - fmax) < tol);
        CHECK(std::abs(F.periodic_min - fmin) < tol);
        CHECK(std::abs(seat.periodic_max - seat_max) < tol);
        // The sleeper-passing response is not nil (the check above could not pass by accident).
        CHECK(F.periodic_max - F.periodic_min > 2 * tol);
    }
}

TEST_CASE("psd: the contact-loss warning and the refusals", "[study][psd]") {
    const auto big =
        study::psd_statistics(mc_case({"vehicle.speed=350km/h", "irregularity.scale=4"}));
    const auto& F = big.loads.front();
    REQUIRE(F.static_value - 3 * F.sigma < 0); // 4 x the low-disturbance track at 350 km/h
    bool warned = false;
    for (const auto& w : big.warnings) warned = warned || w.find("lose contact") != w.npos;
    CHECK(warned);
    CHECK(study::psd_summary(big)["contact_loss_risk"].get<bool>());
    CHECK_THROWS_WITH(study::psd_statistics(mc_case({"irregularity.spectrum=none"})),
                      Catch::Contains("irregularity.spectrum") &&
                          Catch::Contains("random irregularity"));
    CHECK_THROWS_WITH(study::psd_statistics(mc_case({"vehicle.model=force"})),
                      Catch::Contains("vehicle.model"));
}

TEST_CASE("psd: the record's own level: mean square and maximum over a short record",
          "[study][psd]") {
    // What the profile generator does, at a short record: waves of equal amplitude (unit
    // variance in all) and random phase at the multiples of 1 / P of a period P = 5 s, filling
    // 15 to 35 Hz (a flat band: B_e = 20 Hz), seen over T = 0.5 s, a tenth of the period. 2000
    // realisations, sampled at 40 points per period of the fastest wave.
    const double P = 5, T = 0.5, f0 = 15, f1 = 35, dt = 1 / (40 * f1);
    const int R = 2000;
    std::vector<double> fj;
    for (int j = 1; j / P <= f1 + 1e-9; ++j)
        if (j / P >= f0 - 1e-9) fj.push_back(j / P);
    const auto M = fj.size();
    double m2 = 0;
    for (double f : fj) m2 += std::pow(2 * pi * f, 2) / static_cast<double>(M);
    std::mt19937_64 rng(11);
    std::vector<double> ms, maxima;
    const auto steps = static_cast<int>(std::lround(T / dt));
    for (int r = 0; r < R; ++r) {
        std::vector<cplx> z(M), rot(M);
        for (std::size_t j = 0; j < M; ++j) {
            const double ph = 2 * pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
            z[j] = std::polar(std::sqrt(2.0 / static_cast<double>(M)), ph);
            rot[j] = std::polar(1.0, 2 * pi * fj[j] * dt);
        }
        double mx = -1e300, sq = 0;
        for (int k = 0; k < steps; ++k) {
            double x = 0;
            for (std::size_t j = 0; j < M; ++j) {
                x += z[j].real();
                z[j] *= rot[j];
            }
            mx = std::max(mx, x);
            sq += x * x / steps;
        }
        ms.push_back(sq);
        maxima.push_back(mx);
    }
    auto moments = [&](const std::vector<double>& y) {
        double m = 0, v = 0, m4 = 0;
        for (double x : y) m += x / R;
        for (double x : y) v += (x - m) * (x - m) / (R - 1);
        for (double x : y) m4 += std::pow(x - m, 4) / R;
        return std::array<double, 3>{m, v, m4};
    };
    // The flat band's equivalent bandwidth is its width (trapezoidal rule on 400 points: the two
    // edge intervals are half-weighted, a 0.3 % error).
    std::vector<double> fg, sg;
    for (int k = 0; k < 400; ++k) {
        fg.push_back(f0 * std::pow(f1 / f0, k / 399.0));
        sg.push_back(1 / (f1 - f0));
    }
    const double Be = study::equivalent_bandwidth(fg, sg);
    CHECK(Be == Approx(f1 - f0).epsilon(0.003));
    // The record's mean square: its relative variance against (1 / T - 1 / P) / B_e; the
    // standard error of a sample variance from the sample's fourth moment.
    const auto [msm, msv, ms4] = moments(ms);
    const double V = study::record_mean_square_variance(f1 - f0, T, 1 / P);
    const double se_v = std::sqrt((ms4 - msv * msv) / R);
    INFO("mean square " << msm << ", its variance " << msv << " +- " << se_v << "; predicted " << V
                        << ", Gaussian " << 1 / ((f1 - f0) * T));
    CHECK(msm == Approx(1).epsilon(0.02)); // the waves' sum: unit variance (a 1 % spread)
    CHECK(std::abs(msv - V) < 3 * se_v);
    // Rayleigh amplitudes would give 1 / (B_e T) = 0.1: 10 % more, several standard errors here.
    CHECK(std::abs(msv - 1 / ((f1 - f0) * T)) > std::abs(msv - V));
    // The maximum over the record: the Poisson model of one stationary process with the
    // ensemble's sigma holds it; the same model mixed over the record's level (sigma scaled by
    // sqrt(X), X gamma with mean 1 and variance V) counts the level's spread twice.
    const auto [mm, mv, m4] = moments(maxima);
    const double sd = std::sqrt(mv), se = sd / std::sqrt(R);
    // The standard error of a sample std: sqrt(Var(s^2)) / (2 s).
    const double se_sd = std::sqrt((m4 - mv * mv) / R) / (2 * sd);
    const study::PeriodicGaussian g{{0.0}, {0.0}, {1.0}, {std::sqrt(m2)}};
    const auto d = study::maximum_distribution(g, T);
    // The mixture's mean and variance by total expectation and variance over X, in y = ln X
    // (density proportional to exp(k (y - e^y)), k = 1 / V; 81 points over -10 to +6 of its
    // spread, the trapezoidal rule on a smooth bell).
    const double k = 1 / V, sy = std::sqrt(1 / k + 0.5 / (k * k));
    double wsum = 0, e1 = 0, e2 = 0;
    for (int i = 0; i < 81; ++i) {
        const double y = sy * (-10 + 16.0 * i / 80), c = std::exp(0.5 * y);
        const double w = std::exp(k * (y - std::exp(y)) + k);
        const auto dc = study::maximum_distribution({{0.0}, {0.0}, {c}, {c * std::sqrt(m2)}}, T);
        wsum += w;
        e1 += w * dc.mean;
        e2 += w * (dc.std * dc.std + dc.mean * dc.mean);
    }
    const double mix_mean = e1 / wsum, mix_std = std::sqrt(e2 / wsum - mix_mean * mix_mean);
    INFO("maxima: mean " << mm << " +- " << se << ", std " << sd << " +- " << se_sd
                         << "; stationary " << d.mean << ", " << d.std << "; mixed over the level "
                         << mix_mean << ", " << mix_std);
    // The Poisson assumption and the sampling bias the mean as in the test above: three
    // standard errors plus 1 % of it.
    CHECK(std::abs(d.mean - mm) < 3 * se + 0.01 * mm);
    // The std: three standard errors plus 5 % for the Poisson assumption (about independent
    // up-crossings, N = 13 here).
    CHECK(std::abs(d.std - sd) < 3 * se_sd + 0.05 * sd);
    // The mixture's std is 30 % high, many standard errors: the level is already in the model.
    CHECK(mix_std - sd > 10 * se_sd);
}

TEST_CASE("psd: Vanmarcke's bandwidth parameter of a flat band", "[study][psd]") {
    // A response PSD flat between fa and fb: m_k proportional to (wb^(k+1) - wa^(k+1)) / (k + 1),
    // so q^2 = 1 - 3 (fa + fb)^2 / (4 (fa^2 + fa fb + fb^2)) in closed form.
    const auto S = geometry::spectrum_table({1e-6, 1e6}, {1e18, 1e-30});
    const double v = 50;
    for (const auto [fa, fb] : {std::array{20.0, 60.0}, std::array{40.0, 44.0}}) {
        const auto f = study::band_frequencies(v, v / fb, v / fa, 400);
        std::vector<double> h2(f.size());
        for (std::size_t i = 0; i < f.size(); ++i)
            h2[i] = 1 / study::irregularity_psd_hz(S, v, f[i]); // a flat response PSD
        const auto m = study::response_moments(f, h2, S, v);
        const double q =
            std::sqrt(1 - 3 * (fa + fb) * (fa + fb) / (4 * (fa * fa + fa * fb + fb * fb)));
        INFO("band " << fa << " to " << fb << " Hz");
        // The trapezoidal rule in ln f on 400 points per decade: a relative error of some 1e-6 in
        // m0, m1, m2, amplified in 1 - m1^2 / (m0 m2) by the narrow band's small q^2 (7.6e-4).
        CHECK(study::vanmarcke_bandwidth(m) == Approx(q).epsilon(fb - fa > 10 ? 1e-4 : 2e-2));
    }
    CHECK(study::vanmarcke_bandwidth({}) == 0);
}

TEST_CASE("psd: the maximum over a short record of a narrow-band process against a simulation",
          "[study][psd]") {
    // The contact force of the Monte Carlo case at 300 km/h: a band of Vanmarcke's q = 0.22 around
    // 43 Hz, about 13 zero up-crossings over its 0.3 s run. Here: 100 cosines of equal amplitude
    // (unit variance) at random frequencies, uniform in 25 to 65 Hz (a flat band, q = 0.249,
    // nu0 = sqrt((fb^3 - fa^3) / (3 (fb - fa))) = 46.5 Hz), random phases, over T = 0.3 s, the
    // largest value of each of 3000 records (sampled at 4 kHz), against maximum_distribution
    // (Poisson up-crossings) and against Vanmarcke's (1975) clumping correction of the rate,
    // nu(u) (1 - exp(-sqrt(pi / 2) q^1.2 u)) / (1 - exp(-u^2 / 2)), integrated here.
    const double fa = 25, fb = 65, T = 0.3, dt = 1 / 4000.0;
    const int M = 100, R = 3000;
    const double q = std::sqrt(1 - 3 * (fa + fb) * (fa + fb) / (4 * (fa * fa + fa * fb + fb * fb)));
    const double nu0 = std::sqrt((fb * fb * fb - fa * fa * fa) / (3 * (fb - fa)));
    std::mt19937_64 rng(11);
    auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    const auto steps = static_cast<int>(std::lround(T / dt));
    std::vector<double> maxima;
    std::vector<cplx> z(M), rot(M);
    for (int r = 0; r < R; ++r) {
        for (std::size_t j = 0; j < static_cast<std::size_t>(M); ++j) {
            z[j] = std::polar(std::sqrt(2.0 / M), 2 * pi * unit());
            rot[j] = std::polar(1.0, 2 * pi * (fa + (fb - fa) * unit()) * dt);
        }
        double mx = -1e300;
        for (int k = 0; k <= steps; ++k) {
            double x = 0;
            for (auto j = 0u; j < z.size(); ++j) {
                x += z[j].real();
                z[j] *= rot[j];
            }
            mx = std::max(mx, x);
        }
        maxima.push_back(mx);
    }
    double mean = 0, var = 0;
    for (double x : maxima) mean += x / R;
    for (double x : maxima) var += (x - mean) * (x - mean) / (R - 1);
    const double se = std::sqrt(var / R);
    const auto d = study::maximum_distribution({{0.0}, {0.0}, {1.0}, {2 * pi * nu0}}, T);
    // Vanmarcke: P(max < u) = exp(-nu0 T exp(-u^2/2) c(u)), mean = int_0^12 (1 - P) du (P(0) ~ 0).
    double vm = 0;
    const int n = 24000;
    for (int i = 0; i <= n; ++i) {
        const double u = 12.0 * i / n;
        const double c = u > 0 ? (1 - std::exp(-std::sqrt(pi / 2) * std::pow(q, 1.2) * u)) /
                                     (1 - std::exp(-u * u / 2))
                               : 0.0;
        const double P = std::exp(-nu0 * T * std::exp(-u * u / 2) * c);
        vm += (i == 0 || i == n ? 0.5 : 1.0) * (1 - P) * 12.0 / n;
    }
    INFO("q = " << q << ", N = " << nu0 * T << "; simulated mean maximum " << mean << " +- " << se
                << "; Poisson " << d.mean << "; Vanmarcke " << vm);
    // Over so short a record the Poisson model holds for this band: within three standard errors
    // of the simulated mean plus 0.01 (the 4 kHz sampling misses the top of a 65 Hz peak by
    // under 0.1 % of it).
    CHECK(std::abs(d.mean - mean) < 3 * se + 0.01);
    // Vanmarcke's correction, made for long records, puts the mean maximum far too low.
    CHECK(mean - vm > 10 * se);
}
