#pragma once
// Wheel-rail contact laws as pure functions of the penetration delta [m] (positive: wheel and rail
// pressed together). Force positive in compression [N].
#include <cmath>

namespace trackdyn::vehicle {

struct ContactLaw {
    enum class Kind { Hertz, Linear } kind = Kind::Hertz;
    double C_H = 9.3e10; // Hertz constant [N/m^1.5]
    double k_lin = 0;    // linear spring [N/m] (bilateral: it also pulls)
};

struct ContactValue {
    double force; // [N]
    double slope; // dF/d delta [N/m]
};

// Hertz: F = C_H delta^(3/2) for delta > 0, else 0 (loss of contact). Linear: F = k delta.
inline ContactValue contact(const ContactLaw& law, double delta) {
    if (law.kind == ContactLaw::Kind::Linear) return {law.k_lin * delta, law.k_lin};
    if (delta <= 0) return {0.0, 0.0};
    const double s = std::sqrt(delta);
    return {law.C_H * delta * s, 1.5 * law.C_H * s};
}

// Penetration giving force F > 0 (the static state).
inline double contact_penetration(const ContactLaw& law, double F) {
    if (law.kind == ContactLaw::Kind::Linear) return F / law.k_lin;
    return std::cbrt((F / law.C_H) * (F / law.C_H));
}

// Linearised Hertz stiffness at load P0: k_H = (3/2) C_H^(2/3) P0^(1/3).
inline double hertz_linear_stiffness(double C_H, double P0) {
    return 1.5 * std::cbrt(C_H * C_H) * std::cbrt(P0);
}

// Hertz potential energy: int F d delta = (2/5) C_H delta^(5/2).
inline double contact_energy(const ContactLaw& law, double delta) {
    if (law.kind == ContactLaw::Kind::Linear) return 0.5 * law.k_lin * delta * delta;
    return delta > 0 ? 0.4 * law.C_H * delta * delta * std::sqrt(delta) : 0.0;
}

} // namespace trackdyn::vehicle
