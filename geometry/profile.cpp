#include "geometry/profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace trackdyn::geometry {

namespace {
std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

// Slope at node i of the quadratic through nodes i-1, i, i+1 (one-sided at the ends).
double node_slope(const Profile& p, std::size_t i) {
    const auto& x = p.x;
    const auto& z = p.z;
    const std::size_t n = x.size();
    std::size_t a = i == 0 ? 0 : (i == n - 1 ? n - 3 : i - 1);
    const double x0 = x[a], x1 = x[a + 1], x2 = x[a + 2];
    const double z0 = z[a], z1 = z[a + 1], z2 = z[a + 2];
    const double t = x[i];
    // Derivative of the Lagrange quadratic at t.
    return z0 * ((t - x1) + (t - x2)) / ((x0 - x1) * (x0 - x2)) +
           z1 * ((t - x0) + (t - x2)) / ((x1 - x0) * (x1 - x2)) +
           z2 * ((t - x0) + (t - x1)) / ((x2 - x0) * (x2 - x1));
}
} // namespace

void check_profile(const Profile& p, std::size_t min_points) {
    if (p.x.size() != p.z.size())
        throw std::invalid_argument("profile: " + std::to_string(p.x.size()) + " x values but " +
                                    std::to_string(p.z.size()) + " z values");
    if (p.x.size() < min_points)
        throw std::invalid_argument("profile: " + std::to_string(p.x.size()) +
                                    " points, at least " + std::to_string(min_points) +
                                    " are needed");
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.z[i]))
            throw std::invalid_argument("profile: point " + std::to_string(i) +
                                        " is not finite (x = " + num(p.x[i]) +
                                        ", z = " + num(p.z[i]) + ")");
        if (i > 0 && !(p.x[i] > p.x[i - 1]))
            throw std::invalid_argument("profile: x is not strictly increasing at point " +
                                        std::to_string(i) + " (x = " + num(p.x[i - 1]) + " then " +
                                        num(p.x[i]) + " m)");
    }
}

double profile_at(const Profile& p, double x) {
    const auto& xs = p.x;
    if (xs.size() < 3 || xs.size() != p.z.size())
        throw std::invalid_argument("profile_at: the profile needs at least 3 points");
    const double tol = 1e-9 * (xs.back() - xs.front());
    if (!(x >= xs.front() - tol && x <= xs.back() + tol))
        throw std::out_of_range("profile_at: x = " + num(x) + " m is outside the profile [" +
                                num(xs.front()) + ", " + num(xs.back()) + "] m");
    x = std::clamp(x, xs.front(), xs.back());
    auto it = std::upper_bound(xs.begin(), xs.end(), x);
    std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
    if (i >= xs.size() - 1) i = xs.size() - 2;
    const double h = xs[i + 1] - xs[i];
    const double t = (x - xs[i]) / h;
    const double m0 = node_slope(p, i) * h, m1 = node_slope(p, i + 1) * h;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p.z[i] + (t3 - 2 * t2 + t) * m0 +
           (-2 * t3 + 3 * t2) * p.z[i + 1] + (t3 - t2) * m1;
}

Profile resample_uniform(const Profile& p, double dx) {
    check_profile(p, 3);
    if (!(dx > 0) || !std::isfinite(dx))
        throw std::invalid_argument("resample: the step must be > 0 m, got " + num(dx));
    const double span = p.x.back() - p.x.front();
    // The 1e-9 guard keeps the last point when span is a whole number of steps up to round-off.
    const auto n = static_cast<std::size_t>(std::floor(span / dx * (1 + 1e-12) + 1e-9)) + 1;
    Profile r;
    r.x.resize(n);
    r.z.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        r.x[k] = p.x.front() + static_cast<double>(k) * dx;
        r.z[k] = profile_at(p, std::min(r.x[k], p.x.back()));
    }
    return r;
}

Profile detrend(const Profile& p) {
    check_profile(p, 2);
    const double n = static_cast<double>(p.x.size());
    double mx = 0, mz = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        mx += p.x[i];
        mz += p.z[i];
    }
    mx /= n;
    mz /= n;
    double sxx = 0, sxz = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        sxx += (p.x[i] - mx) * (p.x[i] - mx);
        sxz += (p.x[i] - mx) * (p.z[i] - mz);
    }
    const double b = sxx > 0 ? sxz / sxx : 0;
    Profile r = p;
    for (std::size_t i = 0; i < p.x.size(); ++i) r.z[i] = p.z[i] - mz - b * (p.x[i] - mx);
    return r;
}

bool is_uniform(const Profile& p, double* dx) {
    if (p.x.size() < 2) return false;
    const double h = (p.x.back() - p.x.front()) / static_cast<double>(p.x.size() - 1);
    if (dx) *dx = h;
    for (std::size_t i = 1; i < p.x.size(); ++i)
        if (std::abs(p.x[i] - p.x[i - 1] - h) > 1e-6 * h) return false;
    return true;
}

} // namespace trackdyn::geometry
