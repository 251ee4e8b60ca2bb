#include "solver/sdof.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace trackdyn::solver {

SdofHistory integrate_sdof(const Sdof& s, const std::vector<double>& p, double dt, double u0,
                           double v0) {
    if (!(s.m > 0) || !(s.k > 0) || !(s.c >= 0))
        throw std::invalid_argument("integrate_sdof: need m > 0, k > 0, c >= 0");
    if (!(dt > 0) || p.size() < 2)
        throw std::invalid_argument("integrate_sdof: need dt > 0 and at least 2 load samples");
    const double w = std::sqrt(s.k / s.m);
    const double z = s.c / (2 * std::sqrt(s.k * s.m));
    if (z >= 1) throw std::invalid_argument("integrate_sdof: damping ratio must be below 1");
    // Chopra, table 5.2.1: coefficients of the exact solution over one step with a linear load.
    const double sq = std::sqrt(1 - z * z), wd = w * sq;
    const double e = std::exp(-z * w * dt), sn = std::sin(wd * dt), cs = std::cos(wd * dt);
    const double A = e * (z / sq * sn + cs);
    const double B = e * sn / wd;
    const double C = (2 * z / (w * dt) + e * (((1 - 2 * z * z) / (wd * dt) - z / sq) * sn -
                                              (1 + 2 * z / (w * dt)) * cs)) /
                     s.k;
    const double D =
        (1 - 2 * z / (w * dt) + e * ((2 * z * z - 1) / (wd * dt) * sn + 2 * z / (w * dt) * cs)) /
        s.k;
    const double Ap = -e * w / sq * sn;
    const double Bp = e * (cs - z / sq * sn);
    const double Cp = (-1 / dt + e * ((w / sq + z / (dt * sq)) * sn + cs / dt)) / s.k;
    const double Dp = (1 - e * (z / sq * sn + cs)) / (s.k * dt);

    SdofHistory h;
    const std::size_t N = p.size();
    h.t.resize(N);
    h.u.resize(N);
    h.v.resize(N);
    h.a.resize(N);
    double u = u0, v = v0;
    for (std::size_t i = 0; i < N; ++i) {
        h.t[i] = double(i) * dt;
        h.u[i] = u;
        h.v[i] = v;
        h.a[i] = (p[i] - s.c * v - s.k * u) / s.m;
        if (i + 1 == N) break;
        const double un = A * u + B * v + C * p[i] + D * p[i + 1];
        const double vn = Ap * u + Bp * v + Cp * p[i] + Dp * p[i + 1];
        u = un;
        v = vn;
    }
    return h;
}

DipResponse cosine_dip_response(const vehicle::SingleMass& s, double zeta, double a, double n,
                                double after, int steps) {
    if (!(n > 0)) throw std::invalid_argument("cosine_dip_response: T1/Tn must be > 0");
    if (steps < 10) throw std::invalid_argument("cosine_dip_response: need >= 10 steps");
    const double pi = std::numbers::pi;
    const double Tn = s.period(), T1 = n * Tn, w1 = 2 * pi / T1;
    const Sdof sd{s.mass(), 2 * zeta * std::sqrt(s.h_track * s.mass()), s.h_track};
    const double dt = T1 / steps;
    const int total = steps + int(std::ceil(after * Tn / dt));
    // n''(t) = (a/2) w1^2 cos(w1 t) on the defect, 0 after; the load is -m_NSM n''. The jump of
    // n'' at t = T1 is represented exactly by using its value on the defect at the last sample
    // (the linear interpolation then spreads the jump over one step, an O(dt) impulse error of
    // m_NSM a w1^2 dt / 4, far below the tolerances used).
    std::vector<double> p(std::size_t(total) + 1);
    auto ndd = [&](double t, bool on) { return on ? a / 2 * w1 * w1 * std::cos(w1 * t) : 0.0; };
    for (int i = 0; i <= total; ++i) p[i] = -s.m_nsm * ndd(i * dt, i <= steps);
    const SdofHistory h = integrate_sdof(sd, p, dt);
    DipResponse r;
    for (std::size_t i = 0; i < h.t.size(); ++i) {
        const double Q = s.h_track * h.u[i] + sd.c * h.v[i] + s.m_track * h.a[i];
        r.t.push_back(h.t[i]);
        r.mu.push_back(h.t[i] / T1);
        r.z.push_back(h.u[i]);
        r.Q.push_back(Q);
        if (std::abs(h.u[i]) > std::abs(r.z_max)) {
            r.z_max = h.u[i];
            r.mu_z_max = h.t[i] / T1;
        }
        if (Q > r.Q_max) {
            r.Q_max = Q;
            r.mu_Q_max = h.t[i] / T1;
        }
        r.Q_min = std::min(r.Q_min, Q);
    }
    return r;
}

} // namespace trackdyn::solver
