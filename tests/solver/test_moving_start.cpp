// The moving start (solver/coupled.hpp) on an irregularity that is already sloping at t = 0: the
// wheels move with the rail top under them, so a constant gradient, which needs no force, leaves
// the contact force at the static load. References: the static load, and the free vibration of a
// mass on its contact spring after a base-velocity mismatch (docs/dynamics.md, "Start and
// settling").
#include "../sample_car.hpp"
#include "fem/track.hpp"
#include "geometry/defects.hpp"
#include "solver/coupled.hpp"
#include "solver/ida.hpp"
#include "solver/newmark.hpp"
#include "vehicle/contact.hpp"
#include "vehicle/vehicle.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

using namespace trackdyn;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// An almost rigid track (as in test_dynamics.cpp): a rail 1e4 times stiffer than UIC60 on a
// continuous foundation of 1e14 N/m^2, point stiffness 4.5e13 N/m, 4.5e4 times a Hertz contact's.
fem::TrackSpec rigid_track(double length) {
    fem::TrackSpec t;
    t.rail.E = 210e9 * 1e4;
    t.spacing = 0.5;
    t.elements_per_bay = 10;
    t.sleepers = static_cast<int>(std::lround(length / t.spacing)) + 1;
    t.continuous_k = 1e14;
    return t;
}

// A constant gradient: the rail top descends by s per metre (r positive down).
geometry::Irregularity gradient(double s) {
    geometry::Irregularity irr;
    irr.profiles.push_back([s](double x) { return s * x; });
    return irr;
}

// Largest |F_w(t) - F_w(0)| over all wheels for `steps` Newmark steps from `s0`.
double largest_change(const solver::CoupledModel& model, const solver::State& s0, double dt,
                      int steps) {
    solver::NewmarkOptions o;
    o.dt = dt;
    solver::Newmark integ(model, o);
    integ.start(s0);
    double worst = 0;
    for (int i = 0; i < steps; ++i) {
        integ.step();
        for (int w = 0; w < model.wheels(); ++w)
            worst = std::max(worst, std::abs(integ.state().F[w] - s0.F[w]));
    }
    return worst;
}

} // namespace

TEST_CASE("moving start on a constant gradient: the static load, no transient",
          "[solver][dynamics][start]") {
    const double m = 1000, k = 1e8, V = 20, s = 2e-3, dt = 2e-5;
    const fem::TrackModel tm(rigid_track(6));
    vehicle::ContactLaw law;
    law.kind = vehicle::ContactLaw::Kind::Linear;
    law.k_lin = k;
    const solver::CoupledModel model(tm, vehicle::unsprung_mass(m, 0), law, gradient(s), V, 2.0);
    const solver::State s0 = solver::moving_start(model);
    // The wheel moves down the gradient with the rail top: V s.
    CHECK_THAT(s0.yv[0], WithinRel(V * s, 1e-8)); // the rail's own motion: ~1e-10 m/s
    // 2.5 periods of the mass on its contact spring (2 pi sqrt(m / k) = 20 ms).
    const int steps = 2500;
    const double fixed = largest_change(model, s0, dt, steps);
    // Round-off: the rail under the wheel moves by ~1e-13 m between the nodes of the 0.05 m
    // elements, k times that is 1e-5 N; 1e-7 of the load bounds it with room.
    CHECK(fixed < 1e-7 * s0.F[0]);

    // The former start, the wheel at rest while the rail top under it descends at V s: an
    // undamped mass on its spring after a base-velocity jump V s, force amplitude V s sqrt(k m).
    solver::State rest = s0;
    rest.yv.setZero();
    rest.ya.setZero();
    const double ringing = largest_change(model, rest, dt, steps);
    // Newmark's peak sampling (wn dt)^2 / 8 = 5e-6 and the track's compliance 2e-6: 1e-4.
    CHECK_THAT(ringing, WithinRel(V * s * std::sqrt(k * m), 1e-4));
}

TEST_CASE("moving start on a constant gradient: a half car with Hertz wheels follows it",
          "[solver][dynamics][start]") {
    const double V = 50, s = 1e-3;
    const vehicle::HalfCar h = test::sample_car();
    const fem::TrackModel tm(rigid_track(30));
    const solver::CoupledModel model(tm, vehicle::half_car(h), {}, gradient(s), V, 25.0);
    const solver::State s0 = solver::moving_start(model);
    // The whole vehicle translates down the gradient: every bounce DOF at V s, no pitch, no
    // suspension force changing, so no acceleration.
    for (int i = 0; i < model.vehicle().dofs; ++i) {
        INFO(model.vehicle().dof_names[i]);
        const bool pitch = model.vehicle().dof_names[i].find("pitch") != std::string::npos;
        // 1e-8: the rail's own motion under the wheels (the quasi-static field through the
        // elements' interpolation, measured 2e-10 m/s) against V s = 0.05 m/s.
        CHECK_THAT(s0.yv[i], WithinAbs(pitch ? 0.0 : V * s, 1e-8 * V * s));
        CHECK_THAT(s0.ya[i], WithinAbs(0.0, 1e-6)); // round-off of Kv y + F - g [m/s^2]
    }
    // 0.05 s: several periods of the wheels on their Hertz springs (~ 200 Hz).
    const double fixed = largest_change(model, s0, 2e-5, 2500);
    const auto P = vehicle::static_wheel_loads(model.vehicle());
    // Round-off as above; the Hertz spring is 10 times stiffer than the linear one: 1e-6.
    CHECK(fixed < 1e-6 * P.minCoeff());

    // The same start for IDA is consistent (it refuses one that is not) and stays at the load.
    solver::IdaOptions io;
    solver::Ida ida(model, io);
    ida.start(s0);
    double worst = 0;
    while (ida.state().t < 0.02) {
        ida.step();
        for (int w = 0; w < model.wheels(); ++w)
            worst = std::max(worst, std::abs(ida.state().F[w] - s0.F[w]));
    }
    // IDA's local error control (rtol 1e-8 on the ~1 mm wheel displacement): 1e-11..1e-10 m of
    // contact deflection, up to 0.15 N on the 1.5e9 N/m Hertz spring; 1e-5 of the load bounds it
    // (the start at rest rings by 55 kN here).
    CHECK(worst < 1e-5 * P.minCoeff());
}

TEST_CASE("moving start inside a cosine dip: the wheel moves at V r'(x_w)",
          "[solver][dynamics][start]") {
    // r = (a/2)(1 - cos(2 pi (x - x0) / lambda)), the wheel an eighth of the dip in at t = 0:
    // r' = (a/2)(2 pi / lambda) sin(pi / 4).
    const double m = 1000, k = 1e8, V = 20, a = 2e-3, lambda = 10, x0 = 1.0;
    const fem::TrackModel tm(rigid_track(6));
    vehicle::ContactLaw law;
    law.kind = vehicle::ContactLaw::Kind::Linear;
    law.k_lin = k;
    geometry::Irregularity irr;
    irr.dips.push_back({x0, lambda, a});
    const double xw = x0 + lambda / 8;
    const solver::CoupledModel model(tm, vehicle::unsprung_mass(m, 0), law, irr, V, xw);
    const solver::State s0 = solver::moving_start(model);
    const double slope = a / 2 * (2 * std::numbers::pi / lambda) * std::sin(std::numbers::pi / 4);
    // The forward difference over 1 um: truncation (1 um / 2) r'' / r' = 3e-7; the rail's own
    // motion ~1e-10 m/s against V r' = 9e-3 m/s.
    CHECK_THAT(s0.yv[0], WithinRel(V * slope, 1e-6));
    // The static equilibrium stands on the dip: the wheel is r(x_w) plus its penetration down.
    const double r = a / 2 * (1 - std::cos(std::numbers::pi / 4));
    CHECK_THAT(s0.y[0] - s0.delta[0], WithinAbs(r, 1e-9)); // the rigid rail's 2e-10 m deflection
}
