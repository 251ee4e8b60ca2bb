#pragma once
// The Newmark / HHT-alpha scheme's coefficients and a generic linear step, shared by the coupled
// integrator (solver/newmark.cpp) and by any small linear system (tests, single-mass models).
//
// HHT-alpha (Hilber, Hughes, Taylor 1977), alpha in [-1/3, 0] (alpha = 0: Newmark):
//   M a1 + (1 + alpha)(C v1 + K u1) - alpha (C v0 + K u0) = (1 + alpha) f1 - alpha f0
//   u1 = u0 + dt v0 + dt^2 ((1/2 - beta) a0 + beta a1),  v1 = v0 + dt ((1 - gamma) a0 + gamma a1)
// Solving for u1: A u1 = (1 + alpha) f1 - alpha f0 + alpha (C v0 + K u0)
//                        + M (c0 u0 + c2 v0 + c3 a0) + (1 + alpha) C (c1 u0 - b1 v0 - b2 a0)
// with A = c0 M + (1 + alpha)(c1 C + K).
#include <stdexcept>

namespace trackdyn::solver {

struct NewmarkCoefficients {
    double dt, gamma, beta, alpha;
    double c0, c1, c2, c3, b1, b2;
    NewmarkCoefficients(double dt_, double gamma_, double beta_, double alpha_)
        : dt(dt_), gamma(gamma_), beta(beta_), alpha(alpha_) {
        if (!(dt > 0)) throw std::invalid_argument("Newmark: dt must be > 0");
        if (alpha < -1.0 / 3 - 1e-12 || alpha > 0)
            throw std::invalid_argument("HHT alpha must lie in [-1/3, 0]");
        c0 = 1 / (beta * dt * dt);
        c1 = gamma / (beta * dt);
        c2 = 1 / (beta * dt);
        c3 = 1 / (2 * beta) - 1;
        b1 = 1 - gamma / beta;
        b2 = dt * (1 - gamma / (2 * beta));
    }
    static NewmarkCoefficients hht(double dt, double alpha) {
        return {dt, (1 - 2 * alpha) / 2, (1 - alpha) * (1 - alpha) / 4, alpha};
    }
};

// One step of a linear system with dense or sparse M, C, K (Eigen types), given a solver object
// `solve(rhs)` for A = c0 M + (1 + alpha)(c1 C + K). Updates u, v, a in place.
template <class Mat, class Vec, class Solve>
void newmark_linear_step(const NewmarkCoefficients& k, const Mat& M, const Mat& C, const Mat& K,
                         const Vec& f0, const Vec& f1, Solve&& solve, Vec& u, Vec& v, Vec& a) {
    const double al = k.alpha;
    Vec rhs = (1 + al) * f1 - al * f0 + M * (k.c0 * u + k.c2 * v + k.c3 * a) +
              (1 + al) * (C * (k.c1 * u - k.b1 * v - k.b2 * a));
    if (al != 0) rhs += al * (C * v + K * u);
    const Vec u1 = solve(rhs);
    const Vec a1 = k.c0 * (u1 - u) - k.c2 * v - k.c3 * a;
    v += k.dt * ((1 - k.gamma) * a + k.gamma * a1);
    a = a1;
    u = u1;
}

} // namespace trackdyn::solver
