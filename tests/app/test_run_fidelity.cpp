// The dynamic run's fidelity through the binary (docs/dynamics.md): the default mesh against a
// finer one (the loaded element's own bending), the maxima taken after the start has settled on
// a soft track near its critical speed, and every range warning of run, sdof and design found in
// summary.json.
#include "cli_helpers.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using trackdyn::test::Csv;
using trackdyn::test::read_json;
using trackdyn::test::run_trackdyn;
using trackdyn::test::temp_path;
using trackdyn::test::write_text;

namespace {

// The warning of summary.json that contains `part`, or "" when there is none.
std::string warning_with(const nlohmann::json& j, const std::string& part) {
    for (const auto& w : j["warnings"]) {
        const auto s = w.get<std::string>();
        if (s.find(part) != std::string::npos) return s;
    }
    return "";
}

// `trackdyn ARGS --out DIR` (exit code 0 required) and its summary.json.
nlohmann::json summary_of(const std::string& args, const std::string& name) {
    const fs::path d = temp_path(name);
    const auto r = run_trackdyn(args + " --out " + d.string());
    INFO(r.output);
    REQUIRE(r.code == 0);
    auto j = read_json(d / "summary.json");
    fs::remove_all(d);
    return j;
}

// A soft, lightly damped track (20 kN/mm pad and ballast on a rigid base; critical speed about
// 262 m/s) under a moving force at 220 m/s, 0.84 of it, without a defect.
// (after the include of cases/paper_nbs.ini).
const char* soft_track = R"(
[pad]
stiffness = 20kN/mm
damping = 15kN*s/m
[ballast]
stiffness = 20kN/mm
damping = 15kN*s/m
[subgrade]
stiffness = rigid
[vehicle]
model = force
wheel_load = 100kN
speed = 220m/s
[defect]
type = none
[run]
before = 20m
after = 8m
[output]
every = 1000
)";

} // namespace

TEST_CASE("run: the default mesh gives the dynamic increment of a finer one", "[app][run]") {
    // The paper's case at 4 (default) and 16 elements per bay. With the loaded element's own
    // bending in the contact deflection they agree to 0.01 % (docs/dynamics.md: the Richardson
    // limit from 8/16/32 is 5.1217 %); with the nodal interpolation alone 4 per bay gave
    // 5.1930 %, 1.4 % above. The 0.2 % tolerance is the convergence target of the default mesh.
    const auto j4 = summary_of("run cases/paper_dynamic.ini", "mesh4");
    const auto j16 =
        summary_of("run cases/paper_dynamic.ini --set track.elements_per_bay=16", "mesh16");
    const double i4 = j4["dynamic_increment"].get<double>();
    const double i16 = j16["dynamic_increment"].get<double>();
    CHECK(std::abs(i4 - i16) <= 2e-3 * i16);
}

TEST_CASE("run: near the critical speed the maxima are taken after the start has settled",
          "[app][run]") {
    const fs::path casefile = temp_path("soft_track") / "soft.ini";
    write_text(casefile, std::string("include = ") + TRACKDYN_SOURCE_DIR + "/cases/paper_nbs.ini" +
                             soft_track);
    const fs::path d = temp_path("soft_run");
    const auto r = run_trackdyn("run " + casefile.string() + " --out " + d.string());
    INFO(r.output);
    REQUIRE(r.code == 0);
    const auto j = read_json(d / "summary.json");
    CHECK(j["settled"].get<bool>());
    const double settle = j["settling_distance_m"].get<double>();
    CHECK(settle > 0);
    CHECK(settle < 20); // before the end of run.before: the late sleepers below are settled
    CHECK(r.output.find("start settled after") != std::string::npos);
    // The steady state: the late-time deflection maximum at the sleepers the force passes in the
    // last 6 m (x = 0 ... 6 m), long after settling. Measured: uniform to 1e-5 there.
    const Csv env(d / "envelope.csv");
    std::vector<double> late;
    for (std::size_t i = 0; i < env["x_m"].size(); ++i)
        if (env["x_m"][i] >= 0 && env["x_m"][i] <= 6)
            late.push_back(env["rail_deflection_max_m"][i]);
    REQUIRE(late.size() == 11);
    std::sort(late.begin(), late.end());
    const double steady = late[late.size() / 2];
    // The reported maximum (over every sleeper after settling) within 0.3 % of it: the settling
    // test allows 0.1 % of the static deflection under the force, and the sleepers just passed
    // keep a residual of the same order (measured 0.15 %). From the start at rest the whole-run
    // maximum was 5.5 % above the steady state (3.4226 mm against 3.2427 mm).
    CHECK(std::abs(j["rail_deflection_sleeper_max_m"].get<double>() - steady) <= 3e-3 * steady);
    fs::remove_all(d);
    fs::remove_all(casefile.parent_path());
}

TEST_CASE("run: tension in pad and ballast is a warning with its size and place", "[app][run]") {
    // The paper's case without its clamp: behind the dip the rail lifts the pads and sleepers
    // beyond the dead load (the model carries no gravity on the track).
    const fs::path d = temp_path("tension");
    const auto r =
        run_trackdyn("run cases/paper_dynamic.ini --unset pad.clamping_force --out " + d.string());
    REQUIRE(r.code == 0);
    const auto j = read_json(d / "summary.json");
    const Csv env(d / "envelope.csv");
    for (const auto& [what, column] : {std::pair{"rail pad in tension", "rail_seat_force_min_N"},
                                       std::pair{"ballast in tension", "ballast_force_min_N"}}) {
        const std::string w = warning_with(j, what);
        INFO(what);
        REQUIRE(!w.empty());
        CHECK(r.output.find(w) != std::string::npos); // printed too
        // The force and sleeper named are the envelope's most negative.
        const auto& f = env[column];
        const auto k = static_cast<std::size_t>(std::min_element(f.begin(), f.end()) - f.begin());
        char expect[96];
        std::snprintf(expect, sizeof expect, "%.2f kN at sleeper %.0f", f[k] * 1e-3,
                      env["sleeper"][k]);
        CHECK(w.find(expect) != std::string::npos);
    }
    fs::remove_all(d);
}

TEST_CASE("run: a linear pad's clamping force is the pad-tension warning's threshold",
          "[app][run]") {
    // Without pad.clamping_force the paper's case warns of pad tension beyond the dead load (the
    // test above); its size T comes from the envelope. A clamp of T / 2 is still exceeded (T / 2
    // + the rail's dead load over a bay, 0.35 kN, stays below T while T > 0.7 kN: required
    // below), a clamp of T is not; the ballast's warning does not depend on the clamp. The
    // bundled case's own clamp, 20 kN, is not exceeded either.
    const fs::path d = temp_path("clamp0");
    const auto r =
        run_trackdyn("run cases/paper_dynamic.ini --unset pad.clamping_force --out " + d.string());
    REQUIRE(r.code == 0);
    const auto j0 = read_json(d / "summary.json");
    const Csv env(d / "envelope.csv");
    const auto& f = env["rail_seat_force_min_N"];
    const double T = -*std::min_element(f.begin(), f.end());
    fs::remove_all(d);
    REQUIRE(T > 2e3); // [N]: a few times the dead load, so that T / 2 clears it
    CHECK(warning_with(j0, "rail pad in tension").find("give pad.clamping_force") !=
          std::string::npos);

    char half[64], full[64];
    std::snprintf(half, sizeof half, " --set pad.clamping_force=%.1fN", T / 2);
    std::snprintf(full, sizeof full, " --set pad.clamping_force=%.1fN", T);
    const auto jh = summary_of(std::string("run cases/paper_dynamic.ini") + half, "clamph");
    const std::string w = warning_with(jh, "rail pad in tension");
    REQUIRE(!w.empty());
    char named[64];
    std::snprintf(named, sizeof named, "beyond the %.2f kN clamping force", T / 2 * 1e-3);
    CHECK(w.find(named) != std::string::npos);
    CHECK(!warning_with(jh, "ballast in tension").empty());

    const auto jf = summary_of(std::string("run cases/paper_dynamic.ini") + full, "clampf");
    CHECK(warning_with(jf, "rail pad in tension").empty());
    CHECK(!warning_with(jf, "ballast in tension").empty());
    const auto jc = summary_of("run cases/paper_dynamic.ini", "clampc");
    CHECK(warning_with(jc, "rail pad in tension").empty());
    // The clamp changes the warning only: the linear model's answer is the same.
    CHECK(jf["contact_force_max_N"].get<double>() == j0["contact_force_max_N"].get<double>());
    CHECK(jf["rail_seat_force_max_N"].get<double>() == j0["rail_seat_force_max_N"].get<double>());
}

TEST_CASE("run: contact loss is a warning", "[app][run]") {
    const auto loss = summary_of(
        "run cases/paper_dynamic.ini --set defect.depth=2mm --set defect.wavelength=1m", "loss");
    CHECK(loss["contact_lost"].get<bool>());
    CHECK(!warning_with(loss, "contact lost").empty());
}

TEST_CASE("run: a track without damping is a warning", "[app][run]") {
    const auto undamped = summary_of("run cases/paper_dynamic.ini --set pad.damping=0 --set "
                                     "ballast.damping=0 --set subgrade.damping=0",
                                     "undamped");
    CHECK(!warning_with(undamped, "no damping").empty());
    // One damper is enough to stop it.
    const auto damped = summary_of(
        "run cases/paper_dynamic.ini --set pad.damping=0 --set ballast.damping=0", "one_damper");
    CHECK(warning_with(damped, "no damping").empty());
}

TEST_CASE("run: a defect before the start has settled is a warning", "[app][run]") {
    // The defect 1 m after the start: the paper's case needs 2.3 m to settle.
    const auto early = summary_of("run cases/paper_dynamic.ini --set run.before=1m", "early");
    CHECK(!early["settled"].get<bool>());
    CHECK(!warning_with(early, "had not decayed").empty());
}

TEST_CASE("sdof and design: the single mass out of range and pads over a limit", "[app][sdof]") {
    // A 20 mm dip: the single mass's dynamic force exceeds half the wheel load.
    const std::string model = "--set sdof.h_track=85.396kN/mm --set sdof.m_track=426kg "
                              "--set sdof.wheel_load=112.5kN --set sdof.damping_ratio=0.05 ";
    const auto deep = summary_of("sdof " + model + "--set sdof.defect_depth=20mm", "sdof_deep");
    CHECK(!warning_with(deep, "single-mass model's dynamic force").empty());
    const auto mild = summary_of("sdof " + model + "--set sdof.defect_depth=1mm", "sdof_mild");
    CHECK(mild["warnings"].empty());

    // design: a rail-seat limit below every pad's design value flags each pad row.
    const auto d =
        summary_of("design cases/design_pads.ini --set design.limit_seat_load=1kN", "design_limit");
    REQUIRE(d.contains("pads"));
    for (const auto& p : d["pads"]) {
        char label[64];
        std::snprintf(label, sizeof label, "pad %g kN/mm: the design rail-seat force",
                      p["k_static_N_per_m"].get<double>() / 1e6);
        CHECK(!warning_with(d, label).empty());
    }
    const auto deep_design =
        summary_of("design cases/design_pads.ini --set design.defect_depth=20mm", "design_deep");
    CHECK(!warning_with(deep_design, "sigma_NSM of the case").empty());
}
