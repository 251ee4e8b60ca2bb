// The start of a run on a random profile (docs/dynamics.md, "Start and settling"): the wheel starts
// moving with the profile under it, so the first metres carry no start transient and the run's
// largest contact force comes from the track, not from the start. With the wheel starting at
// rest, 7 of these 10 seeds had their largest force in the first 0.2 m (up to 121.4 kN against
// 116 to 117 kN over the rest of the run).
#include "cli_helpers.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

using trackdyn::test::Csv;
using trackdyn::test::run_trackdyn;
using trackdyn::test::temp_path;

TEST_CASE("random profile at 100 km/h: no seed's largest contact force is at the start",
          "[app][run][start]") {
    const auto out = temp_path("random_start");
    for (int seed = 1; seed <= 10; ++seed) {
        INFO("seed " << seed);
        const auto dir = out / std::to_string(seed);
        const auto r = run_trackdyn("run cases/sweep_montecarlo.ini --set vehicle.speed=100km/h"
                                    " --set irregularity.seed=" +
                                    std::to_string(seed) + " --set output.every=1 --out '" +
                                    dir.string() + "' -q");
        INFO(r.output);
        REQUIRE(r.code == 0);
        const Csv ts(dir / "timeseries.csv");
        const auto& x = ts["x_front_m"];
        const auto& F = ts["F_wheel_N"];
        REQUIRE(x.size() > 100);
        double head = 0, rest = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
            (x[i] < x[0] + 0.2 ? head : rest) = std::max(x[i] < x[0] + 0.2 ? head : rest, F[i]);
        // The first 0.2 m (7 ms, about 1.5 periods of the wheel on its Hertz spring) against the
        // remaining 24.8 m: a random maximum lands there with a chance of 1 in 125 per seed.
        CHECK(head < rest);
    }
    std::filesystem::remove_all(out);
}

TEST_CASE("the paper's case: its start transient decays inside the 4 m lead-in",
          "[app][run][start]") {
    // The same case with three times its lead-in is the reference: its start transient has 12 m
    // to decay before the dip, so its maximum is the steady state's to within its own residue.
    const auto out = temp_path("paper_settle");
    const auto r4 =
        run_trackdyn("run cases/paper_dynamic.ini --out '" + (out / "4").string() + "' -q");
    const auto r12 = run_trackdyn("run cases/paper_dynamic.ini --set run.before=12m --out '" +
                                  (out / "12").string() + "' -q");
    INFO(r4.output << r12.output);
    REQUIRE(r4.code == 0);
    REQUIRE(r12.code == 0);
    const auto s4 = trackdyn::test::read_summary(out / "4");
    const auto s12 = trackdyn::test::read_summary(out / "12");
    CHECK(s4["settled"].get<bool>());
    CHECK(s4["settling_distance_m"].get<double>() < 4.0);
    CHECK(r4.output.find("start transient") == std::string::npos);
    // The settling test's own criterion: the remaining transient is below 0.1 % of the wheel
    // load, so the maxima of the two lead-ins agree to that (measured 1e-4).
    const double f4 = s4["contact_force_max_N"].get<double>();
    const double f12 = s12["contact_force_max_N"].get<double>();
    const double P0 = s4["static_wheel_loads_N"][0].get<double>();
    CHECK(std::abs(f4 - f12) < 1e-3 * P0);
    std::filesystem::remove_all(out);
}
