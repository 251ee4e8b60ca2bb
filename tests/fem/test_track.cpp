// The assembled track: DOF numbering, point location, symmetry, mass and stiffness bookkeeping.
#include "fem/track.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <stdexcept>

using namespace trackdyn::fem;

namespace {
TrackSpec small_track(int sleepers, int epb, bool ballast_node) {
    TrackSpec t;
    t.spacing = 0.6;
    t.sleepers = sleepers;
    t.elements_per_bay = epb;
    SupportStack s;
    if (ballast_node) {
        s.ballast_m = 250;
        s.subgrade_k = 80e6;
        s.subgrade_c = 40e3;
        s.shear_k = 7e6;
    }
    t.supports.assign(sleepers, s);
    return t;
}
} // namespace

TEST_CASE("DOFs are numbered along the track", "[fem]") {
    const bool bn = GENERATE(false, true);
    const TrackModel m(small_track(5, 3, bn));
    CHECK(m.rail_nodes() == 13);
    CHECK(m.dofs() == 13 * 2 + 5 * (bn ? 2 : 1));
    int last = -1;
    for (int n = 0; n < m.rail_nodes(); ++n) {
        CHECK(m.w_dof(n) > last); // increasing: a banded matrix in natural order
        last = m.theta_dof(n);
        if (n % 3 == 0) {
            const int s = n / 3;
            CHECK(m.sleeper_dof(s) == m.theta_dof(n) + 1);
            CHECK(m.ballast_dof(s) == (bn ? m.sleeper_dof(s) + 1 : -1));
            last = bn ? m.ballast_dof(s) : m.sleeper_dof(s);
        }
    }
    CHECK(last == m.dofs() - 1);
}

TEST_CASE("locate finds the element and xi, and refuses points off the rail", "[fem]") {
    const TrackModel m(small_track(5, 4, false)); // 2.4 m, elements of 0.15 m
    const RailPoint p = m.locate(0.675);
    CHECK(p.element == 4);
    CHECK(p.xi == Approx(0.5).epsilon(1e-12));
    CHECK(m.locate(2.4).element == 15); // the right end belongs to the last element
    CHECK(m.locate(2.4).xi == Approx(1.0));
    CHECK_THROWS_AS(m.locate(-0.01), std::out_of_range);
    CHECK_THROWS_AS(m.locate(2.41), std::out_of_range);
}

TEST_CASE("assembled matrices: symmetric, the right total mass, ground springs only", "[fem]") {
    const bool bn = GENERATE(false, true);
    const TrackSpec spec = small_track(7, 2, bn);
    const TrackModel m(spec);
    const auto sys = assemble_sparse(m);
    const Eigen::MatrixXd K(sys.K), M(sys.M), C(sys.C);
    CHECK((K - K.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * K.cwiseAbs().maxCoeff());
    CHECK((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * M.cwiseAbs().maxCoeff());
    CHECK((C - C.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * C.cwiseAbs().maxCoeff());
    // Rigid vertical translation of every mass: u^T M u is the total mass.
    Eigen::VectorXd t = Eigen::VectorXd::Zero(m.dofs());
    for (int n = 0; n < m.rail_nodes(); ++n) t[m.w_dof(n)] = 1;
    for (int s = 0; s < spec.sleepers; ++s) {
        t[m.sleeper_dof(s)] = 1;
        if (bn) t[m.ballast_dof(s)] = 1;
    }
    const auto& st = spec.supports[0];
    const double mass =
        spec.rail.mass * spec.length() + spec.sleepers * (st.sleeper_m + st.ballast_m);
    CHECK(t.dot(M * t) == Approx(mass).epsilon(1e-12)); // rounding of a long sum
    // ... and u^T K u is the sum of the springs to the ground (rail and inner springs unstrained).
    const double ground = bn ? st.subgrade_k : st.lower_k();
    CHECK(t.dot(K * t) == Approx(spec.sleepers * ground).epsilon(1e-9));
}

TEST_CASE("inconsistent specifications are refused", "[fem]") {
    TrackSpec t = small_track(5, 2, false);
    t.supports.pop_back();
    CHECK_THROWS_AS(TrackModel(t), std::invalid_argument);
    t = small_track(5, 2, false);
    t.spacing = 0;
    CHECK_THROWS_AS(TrackModel(t), std::invalid_argument);
    t = small_track(1, 2, false);
    CHECK_THROWS_AS(TrackModel(t), std::invalid_argument);
}
