// The recorder updates the per-sleeper envelopes near the wheels at every step and everywhere else
// at a coarse interval (docs/dynamics.md, "What a run records at every step"). These tests run each
// case twice, recording near the wheels and recording everything at every step, and compare.
#include "fem/simd.hpp"
#include "input/case.hpp"
#include "input/case_file.hpp"
#include "study/build_track.hpp"
#include "study/recorder.hpp"
#include "study/run.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

using namespace trackdyn;

namespace {

input::Case load(const std::string& file, const std::vector<std::string>& sets = {}) {
    return input::to_case(
        input::CaseValues::load(std::string(TRACKDYN_SOURCE_DIR) + "/cases/" + file, sets));
}

// Bit equality, NaN equal to NaN (a section outside the moving window reads NaN).
bool same(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

std::vector<double> fields(const study::RunResult::Env& e) {
    return {e.pad_max, e.pad_min, e.bal_max, e.bal_min, e.w_max, e.w_min, e.M_max, e.M_min};
}

struct Comparison {
    int sleepers_on_path = 0; // sleepers between the first wheel's start and the last's end
    int differing_on_path = 0;
    int differing_off_path = 0;
    double worst_off_path = 0; // largest difference off the path / the field's peak magnitude
};

// Runs c both ways; checks everything that must be bit-identical and returns how the envelopes
// of the sleepers on and off the wheels' path compare.
Comparison compare_recordings(const input::Case& c) {
    const auto near = study::run_dynamic(c, {}, 0, study::Recording::near_wheels);
    const auto all = study::run_dynamic(c, {}, 0, study::Recording::everything);
    REQUIRE_FALSE(near.partial);
    REQUIRE_FALSE(all.partial);
    // The time series, the contact-force maxima, the settling: untouched by the envelope rule.
    REQUIRE(near.columns == all.columns);
    REQUIRE(near.series.size() == all.series.size());
    for (std::size_t i = 0; i < near.series.size(); ++i) {
        REQUIRE(near.series[i].size() == all.series[i].size());
        for (std::size_t j = 0; j < near.series[i].size(); ++j)
            REQUIRE(same(near.series[i][j], all.series[i][j]));
    }
    for (std::size_t w = 0; w < near.F_max.size(); ++w) {
        CHECK(same(near.F_max[w], all.F_max[w]));
        CHECK(same(near.F_min[w], all.F_min[w]));
    }
    CHECK(same(near.w_wheel_max, all.w_wheel_max));
    CHECK(near.settled == all.settled);
    CHECK(same(near.settling_time, all.settling_time));
    CHECK(near.warnings == all.warnings);

    // The envelopes. The summary's maxima are their extremes over the sleepers: bit-identical.
    const auto& s = all.setup;
    REQUIRE(near.envelope.size() == all.envelope.size());
    std::vector<double> peak(8, 0.0), ext_near(8, 0.0), ext_all(8, 0.0);
    for (std::size_t j = 0; j < all.envelope.size(); ++j) {
        const auto a = fields(all.envelope[j]), b = fields(near.envelope[j]);
        for (std::size_t f = 0; f < 8; ++f) {
            peak[f / 2] = std::max(peak[f / 2], std::abs(a[f])); // per quantity, max and min
            const bool is_max = f % 2 == 0;
            ext_all[f] =
                j == 0 ? a[f] : (is_max ? std::max(ext_all[f], a[f]) : std::min(ext_all[f], a[f]));
            ext_near[f] =
                j == 0 ? b[f]
                       : (is_max ? std::max(ext_near[f], b[f]) : std::min(ext_near[f], b[f]));
        }
    }
    for (std::size_t f = 0; f < 8; ++f) CHECK(same(ext_near[f], ext_all[f]));

    // The wheels' path on the route: from the last wheel's start to the first wheel's end.
    const double x0 = s.x_start, x1 = s.x_start + s.speed * s.t_end;
    double lo = 1e300, hi = -1e300;
    for (const auto& wh : s.veh.wheels) {
        lo = std::min(lo, x0 + wh.offset);
        hi = std::max(hi, x1 + wh.offset);
    }
    Comparison out;
    for (std::size_t j = 0; j < all.envelope.size(); ++j) {
        const double x = s.track.spacing * static_cast<double>(j);
        const bool on_path = x >= lo && x <= hi;
        out.sleepers_on_path += on_path;
        const auto a = fields(all.envelope[j]), b = fields(near.envelope[j]);
        // The near-wheel envelope samples a subset of the steps: never beyond the full one.
        for (std::size_t f = 0; f < 8; f += 2) {
            CHECK(b[f] <= a[f]);
            CHECK(b[f + 1] >= a[f + 1]);
        }
        bool differs = false;
        for (std::size_t f = 0; f < 8; ++f) {
            if (same(a[f], b[f])) continue;
            differs = true;
            // every sleeper is recorded at least at the start and the end: never left unset
            REQUIRE(std::abs(b[f]) < 1e299);
            if (!on_path)
                out.worst_off_path =
                    std::max(out.worst_off_path, std::abs(a[f] - b[f]) / peak[f / 2]);
        }
        if (differs) ++(on_path ? out.differing_on_path : out.differing_off_path);
    }
    return out;
}

} // namespace

// Off the wheels' path (the track beyond the start and the end) a sleeper's envelope comes from
// the coarse updates, and from the near zone while a wheel at the path's ends reaches it. Its
// extremes there are transients away from the wheels: the start's, waves from the rail's ends, the
// moving window's front edge after each shift. Measured below 4.0e-3 of the quantity's peak over
// the track (the moving window), 9.1e-4 (the half car), 1.2e-4 (one wheel); 1e-2 bounds them.
constexpr double off_path_tolerance = 1e-2;

TEST_CASE(
    "recording near the wheels: a cosine dip under one Hertz wheel equals recording everything",
    "[study]") {
    const auto r = compare_recordings(load("paper_dynamic.ini"));
    CHECK(r.sleepers_on_path > 10);
    CHECK(r.differing_on_path == 0);
    CHECK(r.worst_off_path <= off_path_tolerance);
}

TEST_CASE("recording near the wheels: a half car over a dip equals recording everything",
          "[study]") {
    const auto r = compare_recordings(load("halfcar_dip.ini"));
    CHECK(r.sleepers_on_path > 10);
    CHECK(r.differing_on_path == 0);
    CHECK(r.worst_off_path <= off_path_tolerance);
}

TEST_CASE("recording near the wheels: the moving window equals recording everything", "[study]") {
    const auto r = compare_recordings(load("paper_dynamic.ini", {"solver.window=on"}));
    CHECK(r.sleepers_on_path > 10);
    CHECK(r.differing_on_path == 0);
    CHECK(r.worst_off_path <= off_path_tolerance);
}

TEST_CASE("recording near the wheels: sleepers no wheel comes near are still recorded", "[study]") {
    // paper_dynamic.ini's track reaches 14 m behind the wheel's start, farther than the near
    // zone of 3 pi / beta (7.9 m here; docs/theory.md T1): those sleepers see only the coarse
    // updates.
    const auto c = load("paper_dynamic.ini");
    const auto near = study::run_dynamic(c, {}, 0, study::Recording::near_wheels);
    const auto all = study::run_dynamic(c, {}, 0, study::Recording::everything);
    const auto& s = all.setup;
    const double reach = study::near_decay_lengths * std::numbers::pi / study::nominal_beta(c);
    const double x0 = s.x_start + s.veh.wheels.front().offset;
    int far = 0;
    for (std::size_t j = 0; j < all.envelope.size(); ++j) {
        const double x = s.track.spacing * static_cast<double>(j);
        if (x > x0 - reach - s.track.spacing) continue;
        ++far;
        const auto a = fields(all.envelope[j]), b = fields(near.envelope[j]);
        for (std::size_t f = 0; f < 8; f += 2) {
            // recorded (not the unset +-1e300), and a response was caught: max above min
            REQUIRE(std::abs(b[f]) < 1e299);
            REQUIRE(std::abs(b[f + 1]) < 1e299);
            CHECK(b[f] > b[f + 1]);
            CHECK(b[f] <= a[f]);
            CHECK(b[f + 1] >= a[f + 1]);
        }
    }
    CHECK(far >= 8); // sleepers -30 to -21 of the centre sleeper
}

namespace {

// The envelopes over the instants the maxima run over: from the last restart of the maxima on when
// the run settled (RunResult::settled), else all.
bool counts(const study::RunResult& r, double t) {
    return !r.settled || t >= r.settling_time;
}

} // namespace

TEST_CASE("recording everything: the envelopes are the extremes of the per-step snapshots",
          "[study]") {
    // The snapshots compute each sleeper's forces with solver::support_forces and the rail moment
    // with the general element formula, independently of the envelopes' per-sleeper pass.
    const auto c = load("paper_dynamic.ini", {"run.after=4m"});
    const double dt = study::setup_run(c).dt;
    const auto r = study::run_dynamic(c, {}, dt, study::Recording::everything);
    REQUIRE_FALSE(r.partial);
    REQUIRE(r.snapshots.size() == static_cast<std::size_t>(r.steps + 1));
    const std::size_t n = r.envelope.size();
    std::vector<study::RunResult::Env> e(n);
    double m_peak = 0;
    int counted = 0;
    for (const auto& sn : r.snapshots) {
        if (!counts(r, sn.t)) continue;
        ++counted;
        const int epb = r.setup.track.elements_per_bay;
        for (std::size_t j = 0; j < n; ++j) {
            auto& x = e[j];
            const double M = sn.rail_M[j * static_cast<std::size_t>(epb)];
            x.pad_max = std::max(x.pad_max, sn.seat_force[j]);
            x.pad_min = std::min(x.pad_min, sn.seat_force[j]);
            x.bal_max = std::max(x.bal_max, sn.ballast_force[j]);
            x.bal_min = std::min(x.bal_min, sn.ballast_force[j]);
            x.w_max = std::max(x.w_max, sn.rail_seat_w[j]);
            x.w_min = std::min(x.w_min, sn.rail_seat_w[j]);
            x.M_max = std::max(x.M_max, M);
            x.M_min = std::min(x.M_min, M);
            m_peak = std::max(m_peak, std::abs(M));
        }
    }
    CHECK(counted > 1000);
    REQUIRE(m_peak > 1e3); // a response to compare: the wheel's moment is tens of kN m
    for (std::size_t j = 0; j < n; ++j) {
        const auto a = fields(r.envelope[j]), b = fields(e[j]);
        // forces and deflection: the same Kelvin terms and rail DOF, bit for bit
        for (std::size_t f = 0; f < 6; ++f) CHECK(same(a[f], b[f]));
        // the moment: the seat's point and the rail node's may differ by one rounding of x
        // (sleeper index x spacing against node index x element length), 1e-16 m, and the
        // element's sums by the order of 8 terms: 1e-9 of the peak bounds both
        for (std::size_t f = 6; f < 8; ++f) CHECK(std::abs(a[f] - b[f]) <= 1e-9 * m_peak);
    }
}

TEST_CASE("recording near the wheels: the AVX2 and baseline passes give the same bits", "[study]") {
    namespace simd = fem::simd;
    if (!simd::supported(simd::Isa::Avx2)) {
        WARN("no AVX2 on this CPU: only the baseline pass runs");
        return;
    }
    struct Restore {
        simd::Isa saved = simd::current();
        ~Restore() { simd::force(saved); }
    } restore;
    // The undamped rail on stacks ending on the ground (the four-lane pass), and a damped rail
    // (the moment's C v terms, the compiled pass).
    int differing = 0, compared = 0;
    for (const std::vector<std::string>& sets :
         {std::vector<std::string>{},
          std::vector<std::string>{"rail.damping_mass=2", "rail.damping_stiffness=1e-5"}}) {
        const auto c = load("paper_dynamic.ini", sets);
        simd::force(simd::Isa::Baseline);
        const auto base = study::run_dynamic(c, {}, 0, study::Recording::near_wheels);
        simd::force(simd::Isa::Avx2);
        const auto avx2 = study::run_dynamic(c, {}, 0, study::Recording::near_wheels);
        REQUIRE(base.envelope.size() == avx2.envelope.size());
        for (std::size_t j = 0; j < base.envelope.size(); ++j) {
            const auto a = fields(base.envelope[j]), b = fields(avx2.envelope[j]);
            for (std::size_t f = 0; f < 8; ++f) differing += !same(a[f], b[f]), ++compared;
        }
    }
    CHECK(compared == 2 * 61 * 8); // the paper case's 61 sleepers, twice
    CHECK(differing == 0);
}

TEST_CASE("recording: the section columns follow the moving window as it shifts", "[study]") {
    // A section's point on the rail is located once per origin of the model. Under the moving
    // window the origin moves: the series at the centre sleeper (a rail node) must equal the rail
    // deflection and moment the snapshots compute at that node from scratch at the same step.
    const auto c = load("paper_dynamic.ini", {"solver.window=on"});
    const double dt = study::setup_run(c).dt;
    const auto r = study::run_dynamic(c, {}, dt, study::Recording::near_wheels);
    REQUIRE_FALSE(r.partial);
    REQUIRE(r.snapshots.size() == static_cast<std::size_t>(r.steps + 1));
    auto column = [&r](const std::string& name) {
        for (std::size_t i = 0; i < r.columns.size(); ++i)
            if (r.columns[i] == name) return i;
        FAIL("no column " << name);
        return std::size_t{0};
    };
    const std::size_t cw = column("rail_deflection_x0_m"), cm = column("rail_moment_x0_Nm");
    const long every = c.output.every;
    double w_peak = 0, m_peak = 0;
    for (const auto& sn : r.snapshots)
        for (std::size_t n = 0; n < sn.rail_w.size(); ++n) {
            w_peak = std::max(w_peak, std::abs(sn.rail_w[n]));
            m_peak = std::max(m_peak, std::abs(sn.rail_M[n]));
        }
    REQUIRE(w_peak > 1e-4); // a response to compare: the wheel's deflection is about a millimetre
    int compared = 0, outside = 0;
    double m_diff = 0;           // the largest moment difference / the peak moment
    std::vector<double> origins; // the model's first rail node from the centre sleeper, per row
    for (std::size_t i = 0; i < r.series.size(); ++i) {
        const auto& sn = r.snapshots[i * static_cast<std::size_t>(every)];
        REQUIRE(sn.t == r.series[i][0]);
        // the node at the centre sleeper, if the window covers it (the rail x are from it)
        std::size_t node = sn.rail_x.size();
        for (std::size_t n = 0; n < sn.rail_x.size(); ++n)
            if (std::abs(sn.rail_x[n]) < 1e-9) node = n;
        if (node == sn.rail_x.size()) {
            ++outside;
            CHECK(std::isnan(r.series[i][cw]));
            continue;
        }
        ++compared;
        if (origins.empty() || origins.back() != sn.rail_x.front())
            origins.push_back(sn.rail_x.front());
        // the same node, located from x by the section and by its index in the snapshot: xi
        // differs by a rounding of x / element length at most, 1e-9 of the peaks bounds that
        CHECK(std::abs(r.series[i][cw] - sn.rail_w[node]) <= 1e-9 * w_peak);
        m_diff = std::max(m_diff, std::abs(r.series[i][cm] - sn.rail_M[node]) / m_peak);
    }
    CHECK(compared > 100);
    CHECK(origins.size() >= 3); // the window shifted at least twice while it covered the section
    // The section and the snapshot may take the node's moment from the elements on either side,
    // whose end moments differ by the discretisation (measured 2.9e-4 of the peak); a point left
    // where the window stood before a shift would be a bay or more off, tens of percent.
    CHECK(m_diff <= 1e-3);
    INFO("rows outside the window " << outside);
}
