// The range warnings of a dynamic run (RunResult::warnings): where the result leaves the validity
// of the linear track model or of the run itself. docs/dynamics.md, "Range warnings".
#include "study/build_track.hpp"
#include "study/run.hpp"

#include <cstdio>
#include <string>

namespace trackdyn::study {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c, d);
    return buf;
}

// The most negative pad (or ballast) force of the envelope, when it exceeds what holds the
// rail seat (the sleeper) down: the dead load the model leaves out (it carries no gravity on the
// track), the rail's weight over a bay on a pad, that and the sleeper's weight on the ballast;
// on a pad also the fastening's clamping force when the case gives it (pad.clamping_force).
// Beyond it a real rail seat would open or the sleeper would lift off.
void tension(const RunResult& r, bool pad, std::vector<std::string>& out) {
    constexpr double g = 9.81; // [m/s^2]
    const auto& t = r.setup.track;
    const double clamp = pad ? r.setup.pad_clamp.value_or(0.0) : 0.0;
    double worst = 0, fmin = 0, dead_at = 0;
    int jmin = -1;
    for (int j = 0; j < static_cast<int>(r.envelope.size()); ++j) {
        const double f = pad ? r.envelope[j].pad_min : r.envelope[j].bal_min;
        const double dead = g * (t.rail.mass * t.spacing + (pad ? 0.0 : t.supports[j].sleeper_m));
        const double hold = dead + clamp;
        if (f < -hold && f + hold < worst) worst = f + hold, fmin = f, jmin = j, dead_at = dead;
    }
    if (jmin < 0) return;
    const int n = jmin - centre_sleeper(t);
    const std::string where = fmt("%.2f kN at sleeper %.0f (x = %.2f m from the centre sleeper)",
                                  fmin * 1e-3, n, n * t.spacing);
    const std::string range = "; the linear model's forces there are out of range";
    if (!pad)
        out.push_back("ballast in tension: " + where +
                      fmt(", beyond the %.2f kN dead load of rail and sleeper", dead_at * 1e-3) +
                      ": the sleeper would lift off the ballast" + range);
    else if (r.setup.pad_clamp)
        out.push_back("rail pad in tension: " + where +
                      fmt(", beyond the %.2f kN clamping force (pad.clamping_force) and the %.2f "
                          "kN dead load of the rail over a bay",
                          clamp * 1e-3, dead_at * 1e-3) +
                      ": the rail seat would open" + range);
    else
        out.push_back("rail pad in tension: " + where +
                      fmt(", beyond the %.2f kN dead load of the rail over a bay", dead_at * 1e-3) +
                      ": without the fastening's clamping force the rail seat would open" + range +
                      "; give pad.clamping_force (the fastening's toe load per rail seat) to "
                      "judge it against the clamp");
}

// Nonlinear pads: a rail seat that lifts off, and a correction force left out beyond the zone
// above the stated tolerance.
void nonlinear_pad_warnings(const RunResult& r, std::vector<std::string>& out) {
    const auto& s = r.setup;
    const auto& p = *s.pads;
    const double clamp = p.law.clamping_force();
    int lifted = 0;
    for (const auto& e : r.envelope)
        if (e.pad_min <= -clamp * (1 - 1e-9) && e.pad_min < 1e300) ++lifted;
    if (lifted > 0)
        out.push_back(std::to_string(lifted) +
                      " rail seat(s) lift off the pad during the run (the seat load reaches "
                      "minus the clamping force): the clip then holds the rail with its clamping "
                      "force alone, its own stiffness is not modelled");
    const double P0 = s.static_loads.maxCoeff();
    if (r.pad_left_out > p.tolerance * P0)
        out.push_back(
            fmt("the nonlinear pads beyond pad.zone = %.2f m of a wheel leave out up to "
                "%.3g kN of their law's force (%.2g %% of the wheel load, at t = %.4g s), "
                "more than the stated ",
                p.zone, r.pad_left_out * 1e-3, 100 * r.pad_left_out / P0, r.pad_left_out_t) +
            fmt("%.2g %%; raise pad.zone", 100 * p.tolerance, 0, 0, 0));
}

bool undamped(const RunSetup& s) {
    const auto& t = s.track;
    if (t.rail.rayleigh_mass != 0 || t.rail.rayleigh_stiff != 0) return false;
    if (t.continuous()) return t.continuous_c == 0;
    if (t.on_slab() && t.slab.c != 0) return false;
    for (const auto& st : t.supports)
        if (st.pad_c != 0 || st.ballast_c != 0 || st.subgrade_c != 0 || st.shear_c != 0 ||
            !st.pad_branches.empty() || st.usp_c != 0 || st.mat_c != 0 ||
            !st.usp_branches.empty() || !st.mat_branches.empty())
            return false;
    return true;
}

} // namespace

void add_run_warnings(const Case& c, RunResult& r) {
    const auto& s = r.setup;
    auto& w = r.warnings;
    if (undamped(s))
        w.push_back(
            "the track has no damping (pad, ballast, subgrade and rail damping all 0): free "
            "waves and the wheel's bounce on the track never decay, and every peak "
            "depends on how the run started; give pad.damping and ballast.damping "
            "(docs/case-file.md)");
    if (!s.track.continuous()) {
        // A nonlinear pad carries the clamping force: its seat load may fall to -clamp, where
        // the rail lifts off the pad (the law models it).
        if (!s.pads) tension(r, true, w);
        // On a slab the "ballast" force is the Winkler foundation's: the slab's weight, which
        // the model leaves out, keeps it in compression far beyond what one bay's dead load says.
        if (!s.track.on_slab()) tension(r, false, w);
    }
    if (s.pads) nonlinear_pad_warnings(r, w);
    if (!r.losses.empty()) {
        const auto& l = r.losses.front();
        w.push_back(
            "contact lost " + std::to_string(r.losses.size()) + " time(s), first " +
            s.veh.wheels[l.wheel].name +
            fmt(" from x = %.3f m to %.3f m (%.3f ms)", l.x_start, l.x_end, l.duration * 1e3) +
            ": the wheel leaves the rail and lands again, a P1-type impact follows");
    }
    if (r.settling_checked && !r.settled && !r.partial) {
        const double dist = s.speed * r.settling_check_end;
        if (c.defect.type == input::DefectType::none)
            w.push_back(fmt("the start transient did not decay within the run (%.2f m): the "
                            "maxima include it; lengthen run.before and run.after",
                            dist));
        else
            w.push_back(fmt("the start transient had not decayed when the first wheel reached "
                            "the defect, %.2f m after the start: the maxima include it; "
                            "lengthen run.before",
                            dist));
    }
}

} // namespace trackdyn::study
