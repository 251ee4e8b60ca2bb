#include "geometry/defects.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace trackdyn::geometry {

double Irregularity::at(double x) const {
    constexpr double two_pi = 2 * std::numbers::pi;
    double r = 0;
    for (const auto& d : dips) {
        const double s = x - d.x0;
        if (s > 0 && s < d.wavelength) r += d.depth / 2 * (1 - std::cos(two_pi * s / d.wavelength));
    }
    for (const auto& c : corrugations) {
        const double s = x - c.x0;
        if (s <= 0 || s >= c.length) continue;
        double taper = 1;
        const double edge = std::min(s, c.length - s);
        if (edge < c.wavelength) {
            const double q = std::sin(std::numbers::pi / 2 * edge / c.wavelength);
            taper = q * q;
        }
        r += taper * c.amplitude * std::sin(two_pi * s / c.wavelength);
    }
    for (const auto& j : joints) {
        const double s = std::abs(x - j.x);
        if (s < j.ramp) r += j.total_angle / 2 * (j.ramp - s);
    }
    for (const auto& p : profiles) r += p(x);
    return r;
}

double Irregularity::shortest_wavelength() const {
    double w = std::numeric_limits<double>::infinity();
    for (const auto& d : dips) w = std::min(w, d.wavelength);
    for (const auto& c : corrugations) w = std::min(w, c.wavelength);
    return w;
}

} // namespace trackdyn::geometry
