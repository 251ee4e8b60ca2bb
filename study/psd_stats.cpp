// The PSD method (study/psd_stats.hpp, docs/statistics.md).
#include "study/psd_stats.hpp"

#include "fem/track.hpp"
#include "solver/banded.hpp"
#include "solver/frequency.hpp"
#include "study/build_track.hpp"
#include "study/run.hpp"
#include "vehicle/contact.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace trackdyn::study {

namespace {
using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;
// Frequencies per decade of the harmonic solves and of the PSD integral (trapezoidal in ln f):
// a resonance with damping ratio zeta spans about 2 zeta in ln f, so 80 points per decade put
// several points on any peak damped by more than 2 %.
constexpr int k_per_decade = 80;
} // namespace

double irregularity_psd_hz(const geometry::Spectrum& s, double v, double f) {
    return 2 * pi * geometry::psd(s, 2 * pi * f / v) / v;
}

std::vector<double> band_frequencies(double v, double lambda_min, double lambda_max,
                                     int per_decade) {
    if (!(v > 0) || !(lambda_min > 0) || !(lambda_max > lambda_min) || per_decade < 10)
        throw std::invalid_argument("band_frequencies: expected v > 0, 0 < lambda_min < "
                                    "lambda_max and at least 10 points per decade");
    const double f0 = v / lambda_max, f1 = v / lambda_min;
    const double decades = std::log10(f1 / f0);
    const int n = std::max(2, static_cast<int>(std::ceil(decades * per_decade)) + 1);
    std::vector<double> f(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
        f[static_cast<std::size_t>(k)] = f0 * std::pow(f1 / f0, static_cast<double>(k) / (n - 1));
    f.back() = f1;
    return f;
}

SpectralMoments response_moments(std::span<const double> f, std::span<const double> h2,
                                 const geometry::Spectrum& s, double v) {
    if (f.size() != h2.size() || f.size() < 2)
        throw std::invalid_argument("response_moments: f and h2 need the same size >= 2");
    SpectralMoments m;
    // int g(f) df = int g(f) f d(ln f): the trapezoidal rule in ln f.
    auto g0 = [&](std::size_t k) { return h2[k] * irregularity_psd_hz(s, v, f[k]) * f[k]; };
    for (std::size_t k = 0; k + 1 < f.size(); ++k) {
        const double d = std::log(f[k + 1] / f[k]);
        const double a = g0(k), b = g0(k + 1);
        const double wa = 2 * pi * f[k], wb = 2 * pi * f[k + 1];
        m.m0 += 0.5 * d * (a + b);
        m.m1 += 0.5 * d * (a * wa + b * wb);
        m.m2 += 0.5 * d * (a * wa * wa + b * wb * wb);
    }
    return m;
}

double zero_crossing_rate(const SpectralMoments& m) {
    return m.m0 > 0 ? std::sqrt(m.m2 / m.m0) / (2 * pi) : 0.0;
}

double vanmarcke_bandwidth(const SpectralMoments& m) {
    if (!(m.m0 > 0) || !(m.m2 > 0)) return 0.0;
    return std::sqrt(std::max(0.0, 1 - m.m1 * m.m1 / (m.m0 * m.m2)));
}

PeakFactor davenport_peak_factor(double N) {
    if (!(N > 1))
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    const double r = std::sqrt(2 * std::log(N));
    return {r + std::numbers::egamma / r, pi / (std::sqrt(6.0) * r)};
}

double davenport_quantile(double N, double p) {
    const double x = N / -std::log(p);
    if (!(x >= 1)) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(2 * std::log(x));
}

double upcrossing_rate(const PeriodicGaussian& g, double u) {
    const std::size_t K = g.mean.size();
    if (K == 0 || g.mean_rate.size() != K || g.sigma.size() != K || g.sigma_rate.size() != K)
        throw std::invalid_argument("upcrossing_rate: the four phase samples need one size >= 1");
    const double r2pi = 1 / std::sqrt(2 * pi);
    double nu = 0;
    for (std::size_t k = 0; k < K; ++k) {
        const double s0 = g.sigma[k], s1 = g.sigma_rate[k];
        if (!(s0 > 0) || !(s1 > 0)) continue; // no random part at this phase: no crossing rate
        const double z = (u - g.mean[k]) / s0, x = g.mean_rate[k] / s1;
        const double psi = r2pi * std::exp(-0.5 * x * x) + x * 0.5 * std::erfc(-x / std::sqrt(2.0));
        nu += r2pi * std::exp(-0.5 * z * z) / s0 * s1 * psi;
    }
    return nu / static_cast<double>(K);
}

double equivalent_bandwidth(std::span<const double> f, std::span<const double> s) {
    if (f.size() != s.size() || f.size() < 2)
        throw std::invalid_argument("equivalent_bandwidth: f and s need the same size >= 2");
    double a = 0, b = 0; // int S df, int S^2 df (trapezoidal in ln f, as response_moments)
    for (std::size_t k = 0; k + 1 < f.size(); ++k) {
        const double d = std::log(f[k + 1] / f[k]);
        a += 0.5 * d * (s[k] * f[k] + s[k + 1] * f[k + 1]);
        b += 0.5 * d * (s[k] * s[k] * f[k] + s[k + 1] * s[k + 1] * f[k + 1]);
    }
    return b > 0 ? a * a / b : 0.0;
}

double record_mean_square_variance(double B_e, double T, double df_c) {
    if (!(B_e > 0) || !(T > 0)) return 0.0;
    return std::max(0.0, 1 / T - std::max(0.0, df_c)) / B_e;
}

double ExtremeDistribution::quantile(double p) const {
    if (u.size() < 2 || !(p > cdf.front()) || !(p <= cdf.back()))
        return std::numeric_limits<double>::quiet_NaN();
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), p);
    const auto i = static_cast<std::size_t>(it - cdf.begin());
    const double t = (p - cdf[i - 1]) / (cdf[i] - cdf[i - 1]);
    return u[i - 1] + t * (u[i] - u[i - 1]);
}

ExtremeDistribution maximum_distribution(const PeriodicGaussian& g, double T) {
    if (!(T > 0)) throw std::invalid_argument("maximum_distribution: the duration must be > 0");
    const std::size_t K = g.mean.size();
    double pmax = -1e300, pavg = 0, smax = 0;
    for (std::size_t k = 0; k < K; ++k) {
        pmax = std::max(pmax, g.mean[k]);
        pavg += g.mean[k] / static_cast<double>(K);
        smax = std::max(smax, g.sigma[k]);
    }
    ExtremeDistribution d;
    if (!(smax > 0)) { // deterministic: the periodic part's largest value
        d.u = {pmax, pmax};
        d.cdf = {0, 1};
        d.mean = pmax;
        return d;
    }
    // From the bay-averaged mean (the Poisson model describes excursions above the mean; below it
    // P(max < u) is negligible for the 10 or more crossings the method asks for) to 12 standard
    // deviations above the periodic part's top, where T nu(u) ~ N exp(-72) is nil.
    const double lo = pavg, hi = pmax + 12 * smax;
    constexpr int n = 481; // steps of under 0.03 sigma on a smooth distribution function
    d.u.resize(n);
    d.cdf.resize(n);
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        d.u[k] = lo + (hi - lo) * i / (n - 1);
        d.cdf[k] = std::exp(-T * upcrossing_rate(g, d.u[k]));
        if (k > 0) d.cdf[k] = std::max(d.cdf[k], d.cdf[k - 1]); // a distribution function
    }
    // E[M] = lo + int (1 - F) du, E[(M - lo)^2] = 2 int (u - lo) (1 - F) du (F(lo) ~ 0).
    double m1 = 0, m2 = 0;
    for (std::size_t k = 0; k + 1 < d.u.size(); ++k) {
        const double h = d.u[k + 1] - d.u[k];
        const double a = 1 - d.cdf[k], b = 1 - d.cdf[k + 1];
        m1 += 0.5 * h * (a + b);
        m2 += h * ((d.u[k] - lo) * a + (d.u[k + 1] - lo) * b);
    }
    d.mean = lo + m1;
    d.std = std::sqrt(std::max(0.0, m2 - m1 * m1));
    return d;
}

double PsdLoad::quantile(double p) const {
    // A maximum's quantile p is that of the largest value; a minimum's is minus the (1 - p)
    // quantile of the largest value of -X.
    return sign * extreme.quantile(sign > 0 ? p : 1 - p);
}

const std::vector<std::string>& psd_metrics() {
    static const std::vector<std::string> m{"contact_force_max_N",        "contact_force_min_N",
                                            "dynamic_increment",          "rail_seat_force_max_N",
                                            "ballast_force_max_N",        "ballast_pressure_max_Pa",
                                            "rail_deflection_wheel_max_m"};
    return m;
}

namespace {

// Per response quantity: |H|^2 per frequency, per position in the bay.
struct Transfer {
    std::vector<std::vector<double>> h2; // [position][frequency]
};

SpectralMoments averaged(const Transfer& t, std::span<const double> f, const geometry::Spectrum& s,
                         double v, int only = -1) {
    SpectralMoments a;
    int n = 0;
    for (std::size_t p = 0; p < t.h2.size(); ++p) {
        if (only >= 0 && static_cast<int>(p) != only) continue;
        const auto m = response_moments(f, t.h2[p], s, v);
        a.m0 += m.m0;
        a.m1 += m.m1;
        a.m2 += m.m2;
        ++n;
    }
    a.m0 /= n;
    a.m1 /= n;
    a.m2 /= n;
    return a;
}

// The sleeper-passing response: the case's vehicle on the smooth track (no irregularity, no
// defect, no measured profile), from `bays_before` bays ahead of the centre sleeper, recorded
// at every step while the front wheel crosses the bay after it. Per phase of that bay (front
// wheel over the sleeper at phase 0): the contact force of wheel `jw`, the largest rail-seat and
// sleeper-to-ballast forces of the sleepers around the wheels, the largest rail deflection under
// a contact wheel, each with its rate of change.
struct SleeperPassing {
    std::vector<double> phase, F, dF, seat, dseat, bal, dbal, w, dw;
    bool settled = false;
    double settling_distance = 0, travel = 0;
};

SleeperPassing smooth_track_bay(const input::Case& c, const RunSetup& s, int jw, int bays_before) {
    const double a = s.track.spacing;
    input::Case cs = c;
    cs.irregularity.spectrum = "none";
    cs.irregularity.scale = 1;
    cs.profile.file.clear();
    cs.defect.type = input::DefectType::none;
    cs.run.before = bays_before * a;
    cs.run.after = a;
    cs.output.every = 1;
    cs.output.sections.clear();
    cs.output.sleepers.clear();
    const int behind = static_cast<int>(std::ceil(s.veh.length() / a)) + 1;
    for (int j = -behind; j <= 2; ++j) cs.output.sleepers.push_back(j);
    const RunResult r = run_dynamic(cs);
    if (r.partial) throw CaseError(c.file() + ": the smooth-track run failed: " + r.failure);
    SleeperPassing sp;
    sp.settled = r.settled;
    sp.settling_distance = r.settling_distance;
    sp.travel = r.setup.t_end * r.setup.speed;
    std::vector<std::size_t> seat_cols, bal_cols;
    std::size_t xcol = 0;
    for (std::size_t i = 0; i < r.columns.size(); ++i) {
        const auto& n = r.columns[i];
        if (n == "x_front_m") xcol = i;
        if (n.rfind("rail_seat_force_s", 0) == 0) seat_cols.push_back(i);
        if (n.rfind("ballast_force_s", 0) == 0) bal_cols.push_back(i);
    }
    const auto& veh = r.setup.veh;
    std::vector<double> t, F, seat, bal, w;
    std::vector<double> x;
    for (const auto& row : r.series) {
        x.push_back(row[xcol]);
        t.push_back(row[0]);
        F.push_back(row[static_cast<std::size_t>(r.force_column[static_cast<std::size_t>(jw)])]);
        double sm = -1e300, bm = -1e300, wm = -1e300;
        for (auto k : seat_cols)
            if (std::isfinite(row[k])) sm = std::max(sm, row[k]);
        for (auto k : bal_cols)
            if (std::isfinite(row[k])) bm = std::max(bm, row[k]);
        for (std::size_t j = 0; j < veh.wheels.size(); ++j) {
            if (veh.wheels[j].dof < 0) continue;
            // The wheel's column is followed by its displacement: rail = wheel - penetration.
            const auto fc = static_cast<std::size_t>(r.force_column[j]);
            wm = std::max(wm, row[fc + 1] - vehicle::contact_penetration(r.setup.law, row[fc]));
        }
        seat.push_back(sm);
        bal.push_back(bm);
        w.push_back(wm);
    }
    // The rows of the bay [0, a) of the front wheel, and the rates by central differences.
    auto rate = [&](const std::vector<double>& y, std::size_t k) {
        return (y[k + 1] - y[k - 1]) / (t[k + 1] - t[k - 1]);
    };
    for (std::size_t k = 1; k + 1 < x.size(); ++k) {
        if (!(x[k] >= 0 && x[k] < a)) continue;
        sp.phase.push_back(x[k] / a);
        sp.F.push_back(F[k]);
        sp.dF.push_back(rate(F, k));
        sp.seat.push_back(seat[k]);
        sp.dseat.push_back(rate(seat, k));
        sp.bal.push_back(bal[k]);
        sp.dbal.push_back(rate(bal, k));
        sp.w.push_back(w[k]);
        sp.dw.push_back(rate(w, k));
    }
    if (sp.phase.size() < 8)
        throw CaseError(c.file() + ": the smooth-track run has fewer than 8 steps over a bay");
    return sp;
}

} // namespace

PsdStatistics psd_statistics(const input::Case& c, bool sleeper_passing) {
    const auto t_start = std::chrono::steady_clock::now();
    const auto& ir = c.irregularity;
    refuse_slab(c, "the PSD method");
    if (ir.spectrum == "none")
        throw CaseError(c.where("irregularity.spectrum") +
                        "the PSD method needs a random irregularity: set irregularity.spectrum "
                        "(e.g. german-low)");
    const RunSetup s = setup_run(c);
    const geometry::Spectrum spec = geometry::spectrum_by_name(ir.spectrum);
    const double v = s.speed;
    const auto& veh = s.veh;

    PsdStatistics out;
    out.speed = v;
    out.duration = s.t_end;
    out.warnings = s.warnings;

    // The wheels in contact (a moving force does not follow the profile) and their linearised
    // contact stiffness.
    std::vector<int> cw;
    for (std::size_t w = 0; w < veh.wheels.size(); ++w)
        if (veh.wheels[w].dof >= 0) cw.push_back(static_cast<int>(w));
    if (cw.empty())
        throw CaseError(c.where("vehicle.model") +
                        "the PSD method needs a wheel in contact (a moving force does not follow "
                        "the irregularity): use unsprung, quarter or halfcar");
    const int W = static_cast<int>(cw.size());
    out.wheels = W;
    for (int j : cw) {
        const double P0 = s.static_loads[j];
        out.k_hertz.push_back(s.law.kind == vehicle::ContactLaw::Kind::Linear
                                  ? s.law.k_lin
                                  : vehicle::hertz_linear_stiffness(s.law.C_H, P0));
    }

    // The track of the run and the positions: the vehicle centred on the centre sleeper with its
    // front wheel over a sleeper, then moved through one bay node by node.
    const fem::TrackModel model(s.track);
    const fem::SparseSystem sys = fem::assemble_sparse(model);
    const auto& tr = s.track;
    const double a = tr.spacing;
    const double x_front = centre_x(tr) + a * std::round(0.5 * veh.length() / a);
    const int P = tr.continuous() ? 1 : tr.elements_per_bay;
    const double le = model.element_length();
    const int n = model.dofs();
    const int NW = static_cast<int>(veh.wheels.size());
    // Shape vectors of every wheel (contact or force) at every position; the local bending of
    // the loaded element per unit force.
    Eigen::MatrixXcd N = Eigen::MatrixXcd::Zero(n, NW * P);
    Eigen::MatrixXd local = Eigen::MatrixXd::Zero(NW, P);
    std::vector<fem::RailPoint> pts(static_cast<std::size_t>(NW * P));
    for (int p = 0; p < P; ++p)
        for (int w = 0; w < NW; ++w) {
            const double x = x_front + veh.wheels[static_cast<std::size_t>(w)].offset + p * le;
            fem::RailPoint rp;
            try {
                rp = model.locate(x);
            } catch (const std::out_of_range&) {
                throw CaseError(c.where("vehicle.model") + "the vehicle (" +
                                std::to_string(veh.length()) + " m) does not fit on the track");
            }
            pts[static_cast<std::size_t>(p * NW + w)] = rp;
            const auto sh = model.shape(rp);
            const auto d = model.element_dofs(rp.element);
            for (int i = 0; i < 4; ++i) N(d[static_cast<std::size_t>(i)], p * NW + w) += sh[i];
            local(w, p) = model.local_bending_w(rp, x, 1.0);
        }
    const int sc = static_cast<int>(std::lround(x_front / a)); // the sleeper under the front wheel
    const double area = c.sleeper.bearing_area;
    const bool has_seats = !tr.continuous();

    // Static state: every wheel's static load, the vehicle at position 0.
    double seat0 = 0, bal0 = 0, w0 = -1e300;
    {
        Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu(sys.K);
        if (lu.info() != Eigen::Success)
            throw CaseError(c.file() + ": the track's stiffness matrix is singular");
        for (int p = 0; p < P; ++p) {
            Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
            for (int w = 0; w < NW; ++w) rhs += N.col(p * NW + w).real() * s.static_loads[w];
            const Eigen::VectorXd u0 = lu.solve(rhs);
            for (int w = 0; w < NW; ++w) {
                const auto& rp = pts[static_cast<std::size_t>(p * NW + w)];
                const auto sh = model.shape(rp);
                const auto d = model.element_dofs(rp.element);
                double ww = local(w, p) * s.static_loads[w];
                for (int i = 0; i < 4; ++i) ww += sh[i] * u0[d[static_cast<std::size_t>(i)]];
                w0 = std::max(w0, ww);
            }
            if (p == 0 && has_seats) {
                const auto sf = fem::support_forces(model, sc, u0);
                seat0 = sf.pad;
                bal0 = sf.ballast;
            }
        }
    }

    // Harmonic solves over the band.
    const auto f = band_frequencies(v, ir.band_min, ir.band_max, k_per_decade);
    const std::size_t nf = f.size();
    out.f_min = f.front();
    out.f_max = f.back();
    Transfer tW, tSeat, tBal; // rail deflection under the wheels (largest), seat and ballast
    std::vector<Transfer> tFw(static_cast<std::size_t>(W)); // contact force per contact wheel
    for (auto* t : {&tW, &tSeat, &tBal})
        t->h2.assign(static_cast<std::size_t>(P), std::vector<double>(nf));
    for (auto& t : tFw) t.h2.assign(static_cast<std::size_t>(P), std::vector<double>(nf));

    const int pb = std::max({1, solver::half_bandwidth(sys.K), solver::half_bandwidth(sys.M),
                             solver::half_bandwidth(sys.C)});
    const auto bK = solver::lower_band(sys.K, pb), bM = solver::lower_band(sys.M, pb);
    const auto bC =
        sys.C.nonZeros() ? solver::lower_band(sys.C, pb) : std::vector<double>(bK.size(), 0.0);
    const int nv = veh.dofs;
    std::vector<std::string> failed(nf);
#pragma omp parallel for schedule(dynamic, 4)
    for (long kk = 0; kk < static_cast<long>(nf); ++kk) {
        const auto k = static_cast<std::size_t>(kk);
        const double w = 2 * pi * f[k], w2 = w * w;
        // Track: U = D^-1 N (time-domain model: no hysteretic H).
        std::vector<cplx> band(bK.size());
        for (std::size_t j = 0; j < band.size(); ++j) band[j] = cplx(bK[j] - w2 * bM[j], w * bC[j]);
        solver::ComplexBandedLDLT ldlt;
        Eigen::MatrixXcd U = N;
        if (ldlt.factor(n, pb, std::move(band))) {
            ldlt.solve(U.data(), static_cast<int>(U.cols()), static_cast<int>(U.rows()));
        } else {
            Eigen::SparseMatrix<cplx> D = sys.K.cast<cplx>();
            D += sys.M.cast<cplx>() * cplx(-w2, 0) + sys.C.cast<cplx>() * cplx(0, w);
            Eigen::SparseLU<Eigen::SparseMatrix<cplx>, Eigen::COLAMDOrdering<int>> lu(D);
            if (lu.info() != Eigen::Success) {
                failed[k] =
                    "the track's dynamic stiffness is singular at " + std::to_string(f[k]) + " Hz";
                continue;
            }
            U = lu.solve(N);
        }
        // Vehicle receptance at the contact wheels: y_w = -A_v F.
        Eigen::MatrixXcd Dv =
            veh.K.cast<cplx>() - w2 * veh.M.cast<cplx>() + cplx(0, w) * veh.C.cast<cplx>();
        Eigen::MatrixXcd E = Eigen::MatrixXcd::Zero(nv, W);
        for (int j = 0; j < W; ++j) E(veh.wheels[static_cast<std::size_t>(cw[j])].dof, j) = 1;
        const Eigen::MatrixXcd Av = E.transpose() * Dv.partialPivLu().solve(E);
        // The irregularity at wheel j lags the front wheel's by -offset / v.
        Eigen::VectorXcd e(W);
        for (int j = 0; j < W; ++j)
            e[j] = std::exp(cplx(0, w * veh.wheels[static_cast<std::size_t>(cw[j])].offset / v));
        for (int p = 0; p < P; ++p) {
            // Track receptance between the contact wheels.
            Eigen::MatrixXcd At(W, W);
            for (int i = 0; i < W; ++i)
                for (int j = 0; j < W; ++j)
                    At(i, j) = N.col(p * NW + cw[i]).dot(U.col(p * NW + cw[j])) +
                               (i == j ? cplx(local(cw[i], p), 0) : cplx(0, 0));
            // N is real: dot() conjugates its first argument, which leaves N^T U.
            Eigen::MatrixXcd B = Av + At;
            for (int j = 0; j < W; ++j) B(j, j) += 1 / out.k_hertz[static_cast<std::size_t>(j)];
            // delta = y - w - r = 0 linearised: F = -B^-1 r.
            const Eigen::VectorXcd Fh = -B.partialPivLu().solve(e);
            const Eigen::VectorXcd ww = At * Fh;
            const auto pk = static_cast<std::size_t>(p);
            for (int j = 0; j < W; ++j)
                tFw[static_cast<std::size_t>(j)].h2[pk][k] = std::norm(Fh[j]);
            double wmax = 0;
            for (int j = 0; j < W; ++j) wmax = std::max(wmax, std::norm(ww[j]));
            tW.h2[pk][k] = wmax;
            if (p == 0 && has_seats) {
                Eigen::VectorXcd u = Eigen::VectorXcd::Zero(n);
                for (int j = 0; j < W; ++j) u += U.col(p * NW + cw[j]) * Fh[j];
                const Eigen::VectorXcd vel = cplx(0, w) * u;
                const Eigen::VectorXd ur = u.real(), ui = u.imag(), vr = vel.real(),
                                      vi = vel.imag();
                const auto fr = fem::support_forces(model, sc, ur, &vr);
                const auto fi = fem::support_forces(model, sc, ui, &vi);
                tSeat.h2[0][k] = std::norm(cplx(fr.pad, fi.pad));
                tBal.h2[0][k] = std::norm(cplx(fr.ballast, fi.ballast));
            }
        }
    }
    for (const auto& m : failed)
        if (!m.empty()) throw CaseError(c.file() + ": " + m);

    // irregularity.scale multiplies the profile, so every response's sigma.
    const double amp = ir.scale;
    out.irregularity_sigma =
        amp * std::sqrt(geometry::band_variance(spec, ir.band_min, ir.band_max));
    const double T = out.duration;
    // The profile's period (the generator's, study/run_setup.cpp: the track plus two steps, at
    // least one longest wavelength) sets the spacing of its waves in frequency at this speed.
    const double period = std::max(std::ceil(tr.length() / ir.step + 2) * ir.step, ir.band_max);
    const double df_c = v / period;
    const int mid = P / 2; // the midspan node (elements_per_bay even: exactly; odd: the nearer)
    // The contact wheel whose force has the largest sigma relative to its load carries the
    // contact metrics (one wheel: that wheel).
    std::size_t jf = 0;
    double best = -1;
    for (std::size_t j = 0; j < tFw.size(); ++j) {
        const double sg = std::sqrt(averaged(tFw[j], f, spec, v).m0);
        if (sg > best) best = sg, jf = j;
    }
    const double P0 = s.static_loads[cw[jf]];
    // The sleeper-passing response (a discrete support only), from ten bays of approach, doubled
    // up to forty until the run's settling test finds the start transient decayed (at 250 to
    // 350 km/h on the Monte Carlo case it needs 11 to 17 bays).
    SleeperPassing sp;
    if (has_seats && sleeper_passing) {
        int bays_before = 10;
        for (;; bays_before *= 2) {
            sp = smooth_track_bay(c, s, cw[jf], bays_before);
            if (sp.settled || bays_before >= 40) break;
        }
        out.periodic = true;
        out.periodic_run_s = sp.travel / v;
        if (!sp.settled)
            out.warnings.push_back("the smooth-track run for the sleeper-passing response did "
                                   "not settle within " +
                                   std::to_string(bays_before) +
                                   " bays: its start transient is part of the periodic response");
    }
    // At most 96 phases of the bay enter the crossing rate (the sleeper-passing response is
    // smooth on that scale: its fastest part, the wheel on its contact spring, is damped out).
    const std::size_t stride = std::max<std::size_t>(1, (sp.phase.size() + 95) / 96);
    auto load = [&](const std::string& metric, const Transfer& t, double stat, double scale,
                    double sign, bool bay, const std::vector<double>* per,
                    const std::vector<double>* dper, double per_off, double per_mul) {
        scale *= amp;
        PsdLoad L;
        L.metric = metric;
        L.static_value = stat;
        L.sign = sign;
        const auto m = bay ? averaged(t, f, spec, v) : averaged(t, f, spec, v, 0);
        L.sigma = std::sqrt(m.m0) * scale;
        L.sigma_sleeper = std::sqrt(averaged(t, f, spec, v, 0).m0) * scale;
        L.sigma_midspan = bay ? std::sqrt(averaged(t, f, spec, v, mid).m0) * scale : L.sigma;
        L.nu0 = zero_crossing_rate(m);
        L.q = vanmarcke_bandwidth(m);
        L.peaks = L.nu0 * T;
        // The moments at each position of the bay (one position: the seat under the wheel).
        std::vector<SpectralMoments> mp;
        for (int q = 0; q < (bay ? P : 1); ++q) mp.push_back(averaged(t, f, spec, v, q));
        PeriodicGaussian g;
        auto add = [&](double phase, double value, double value_rate) {
            const double qq = phase * static_cast<double>(mp.size());
            const auto q0 = static_cast<std::size_t>(std::floor(qq)) % mp.size();
            const auto q1 = (q0 + 1) % mp.size();
            const double fr = qq - std::floor(qq);
            const double m0 = (1 - fr) * mp[q0].m0 + fr * mp[q1].m0;
            const double m2 = (1 - fr) * mp[q0].m2 + fr * mp[q1].m2;
            g.mean.push_back(sign * value);
            g.mean_rate.push_back(sign * value_rate);
            g.sigma.push_back(std::sqrt(m0) * scale);
            g.sigma_rate.push_back(std::sqrt(m2) * scale);
        };
        L.periodic_min = L.periodic_max = stat;
        if (per) {
            L.periodic_min = 1e300;
            L.periodic_max = -1e300;
            for (std::size_t k = 0; k < per->size(); k += stride) {
                const double val = ((*per)[k] - per_off) * per_mul;
                add(sp.phase[k], val, (*dper)[k] * per_mul);
                L.periodic_min = std::min(L.periodic_min, val);
                L.periodic_max = std::max(L.periodic_max, val);
            }
        } else {
            for (std::size_t q = 0; q < mp.size(); ++q)
                add(static_cast<double>(q) / static_cast<double>(mp.size()), stat, 0);
        }
        // The spread of the run's own level: B_e of the response PSD (averaged over the
        // positions used) and the relative variance of the run's mean square.
        std::vector<double> sr(f.size(), 0.0);
        const std::size_t np = bay ? t.h2.size() : 1;
        for (std::size_t q = 0; q < np; ++q)
            for (std::size_t k = 0; k < f.size(); ++k)
                sr[k] += t.h2[q][k] * irregularity_psd_hz(spec, v, f[k]) / static_cast<double>(np);
        L.bandwidth = equivalent_bandwidth(f, sr);
        const double V = record_mean_square_variance(L.bandwidth, T, df_c);
        // The std of the run's sigma relative to its mean: sqrt(X) for X gamma with mean 1 and
        // variance V, to second order in V.
        L.record_sigma_cv = std::sqrt(V) / 2;
        L.extreme = maximum_distribution(g, T);
        L.extreme_mean = sign * L.extreme.mean;
        L.extreme_std = L.extreme.std;
        return L;
    };
    const auto& tc = tFw[jf];
    const bool sp_on = out.periodic;
    auto P_ = [&](const std::vector<double>& x) { return sp_on ? &x : nullptr; };
    out.loads.push_back(load("contact_force_max_N", tc, P0, 1, 1, true, P_(sp.F), P_(sp.dF), 0, 1));
    out.loads.push_back(
        load("contact_force_min_N", tc, P0, 1, -1, true, P_(sp.F), P_(sp.dF), 0, 1));
    out.loads.push_back(
        load("dynamic_increment", tc, 0, 1 / P0, 1, true, P_(sp.F), P_(sp.dF), P0, 1 / P0));
    if (has_seats) {
        out.loads.push_back(load("rail_seat_force_max_N", tSeat, seat0, 1, 1, false, P_(sp.seat),
                                 P_(sp.dseat), 0, 1));
        out.loads.push_back(
            load("ballast_force_max_N", tBal, bal0, 1, 1, false, P_(sp.bal), P_(sp.dbal), 0, 1));
        out.loads.push_back(load("ballast_pressure_max_Pa", tBal, bal0 / area, 1 / area, 1, false,
                                 P_(sp.bal), P_(sp.dbal), 0, 1 / area));
    }
    out.loads.push_back(
        load("rail_deflection_wheel_max_m", tW, w0, 1, 1, true, P_(sp.w), P_(sp.dw), 0, 1));

    const auto& fc = out.loads.front();
    if (fc.static_value - 3 * fc.sigma < 0) {
        char b[300];
        std::snprintf(b, sizeof b,
                      "the static contact force minus 3 sigma is below zero (%.4g kN - 3 x %.4g "
                      "kN): the wheel would lose contact on this irregularity and the linear PSD "
                      "method does not hold; use the Monte Carlo method",
                      fc.static_value * 1e-3, fc.sigma * 1e-3);
        out.warnings.emplace_back(b);
    }
    for (const auto& L : out.loads)
        if (!(L.peaks > 10)) {
            out.warnings.push_back(L.metric + ": only " + std::to_string(L.peaks) +
                                   " zero up-crossings expected over the run: Davenport's peak "
                                   "factor is not accurate below about 10");
            break;
        }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return out;
}

nlohmann::json psd_summary(const PsdStatistics& s) {
    nlohmann::json j;
    j["method"] = "psd";
    j["speed_m_per_s"] = s.speed;
    j["duration_s"] = s.duration;
    j["f_min_Hz"] = s.f_min;
    j["f_max_Hz"] = s.f_max;
    j["irregularity_sigma_m"] = s.irregularity_sigma;
    j["contact_wheels"] = s.wheels;
    j["hertz_linear_stiffness_N_per_m"] = s.k_hertz;
    nlohmann::json loads = nlohmann::json::object();
    for (const auto& L : s.loads)
        loads[L.metric] = {{"static", L.static_value},
                           {"sigma", L.sigma},
                           {"sigma_sleeper", L.sigma_sleeper},
                           {"sigma_midspan", L.sigma_midspan},
                           {"zero_crossing_rate_per_s", L.nu0},
                           {"peaks", L.peaks},
                           {"extreme_mean", L.extreme_mean},
                           {"extreme_std", L.extreme_std},
                           {"periodic_min", L.periodic_min},
                           {"periodic_max", L.periodic_max},
                           {"bandwidth_Hz", L.bandwidth},
                           {"record_sigma_cv", L.record_sigma_cv},
                           {"bandwidth_q", L.q}};
    j["loads"] = loads;
    j["sleeper_passing"] = s.periodic;
    j["sleeper_passing_run_s"] = s.periodic_run_s;
    j["contact_loss_risk"] =
        !s.loads.empty() && s.loads.front().static_value - 3 * s.loads.front().sigma < 0;
    j["warnings"] = s.warnings;
    return j;
}

} // namespace trackdyn::study
