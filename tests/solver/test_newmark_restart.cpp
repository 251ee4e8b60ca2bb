// The integrator's influence-column cache must survive a restart: start() again from the same
// state gives the same history (a stale least-recently-used order once evicted a column that
// the same step still needed, and the contact Newton iteration failed).
#include "fem/track.hpp"
#include "solver/coupled.hpp"
#include "solver/newmark.hpp"
#include "vehicle/vehicle.hpp"

#include <catch2/catch.hpp>

using namespace trackdyn;

TEST_CASE("Newmark restarted from the same state repeats its history", "[solver][newmark]") {
    fem::TrackSpec t;
    t.sleepers = 41;
    t.elements_per_bay = 2;
    t.supports.assign(t.sleepers, fem::SupportStack{});
    const fem::TrackModel track(t);
    geometry::Irregularity irr;
    irr.dips.push_back({13.0, 1.2, 1e-3});
    const solver::CoupledModel m(track, vehicle::unsprung_mass(1000, 100e3), {}, irr, 40.0, 10.0);
    solver::NewmarkOptions o;
    o.dt = 2e-5;
    solver::Newmark nm(m, o);
    const auto s0 = solver::static_equilibrium(m, 0);
    std::vector<double> first;
    nm.start(s0);
    for (int k = 0; k < 3000; ++k) { // 2.4 m: the wheel crosses 8 bays and the dip
        nm.step();
        first.push_back(nm.state().F[0]);
    }
    nm.start(s0);
    for (int k = 0; k < 3000; ++k) {
        nm.step();
        // The cached columns are the same numbers, so the history repeats to the last bit.
        REQUIRE(nm.state().F[0] == first[k]);
    }
    CHECK(*std::max_element(first.begin(), first.end()) >
          100e3 + 1000 * vehicle::g0); // the dip acted
}
