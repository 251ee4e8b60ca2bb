// setup_run: from a case to everything a dynamic run needs, each step checked against the keys
// that set it (docs/dynamics.md).
#include "fem/closed_forms.hpp"
#include "geometry/synthesis.hpp"
#include "solver/time_step.hpp"
#include "study/build_track.hpp"
#include "study/measured_profile.hpp"
#include "study/pad_nonlinear.hpp"
#include "study/run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

namespace trackdyn::study {

namespace {

using input::DefectType;

// The defect's extent [d0, d1] from the centre sleeper [m].
std::pair<double, double> defect_span(const input::DefectKeys& d) {
    double len = 0;
    if (d.type == DefectType::cosine) len = d.wavelength;
    if (d.type == DefectType::corrugation) len = d.length;
    if (d.type == DefectType::joint) return {d.position - d.ramp, d.position + d.ramp};
    return {d.position, d.position + len};
}

void contact_law(const Case& c, RunSetup& s) {
    const double P0 = s.static_loads.maxCoeff();
    s.law.C_H = c.contact.hertz_constant;
    if (c.contact.law == input::ContactLawKind::linear) {
        s.law.kind = vehicle::ContactLaw::Kind::Linear;
        s.law.k_lin =
            c.contact.linear_stiffness.value_or(vehicle::hertz_linear_stiffness(s.law.C_H, P0));
    }
}

// The vehicle and the defect on the track, 2 pi / beta away from its ends.
void check_on_track(const Case& c, const RunSetup& s, double d0, double d1, double finish) {
    const auto& t = s.track;
    const double xc = centre_x(t), L = t.length(), Lv = s.veh.length();
    // A vehicle longer than the track, or a defect off it, would otherwise only show up as "the
    // track is too short for the run"; name them first.
    if (Lv >= L) {
        std::ostringstream m;
        m << c.where("track.sleepers") << "the vehicle (" << Lv
          << " m from its first to its last wheel) is longer than the track (" << L
          << " m); use more sleepers or auto";
        throw CaseError(m.str());
    }
    if (c.defect.type != DefectType::none && (xc + d0 < 0 || xc + d1 > L)) {
        std::ostringstream m;
        m << c.where("defect.position") << "the defect spans " << d0 << " to " << d1
          << " m from the centre sleeper, off the track (" << -xc << " to " << L - xc << " m)";
        throw CaseError(m.str());
    }
    const double decay = 2 * std::numbers::pi / nominal_beta(c);
    const double lo = s.x_start - Lv, hi = xc + finish;
    if (lo < decay || hi > L - decay) {
        std::ostringstream m;
        m << c.where("track.sleepers") << "the track (" << L << " m) is too short for the run: the "
          << "wheels travel from " << lo - xc << " to " << hi - xc
          << " m from the centre sleeper (vehicle length " << Lv << " m) and must stay " << decay
          << " m (2 pi / beta) from the ends; use more sleepers or auto";
        throw CaseError(m.str());
    }
}

void add_defect(const Case& c, double xc, geometry::Irregularity& irr) {
    const auto& d = c.defect;
    if (d.type == DefectType::cosine) irr.dips.push_back({xc + d.position, d.wavelength, d.depth});
    if (d.type == DefectType::corrugation)
        irr.corrugations.push_back({xc + d.position, d.length, d.wavelength, d.amplitude});
    if (d.type == DefectType::joint) irr.joints.push_back({xc + d.position, d.angle, d.ramp});
}

// A random profile over the whole track (x = 0 at its first node), synthesised once per run from
// the seed alone: the same seed gives the same bits whatever the thread or rank.
void add_random_profile(const Case& c, RunSetup& s) {
    const auto& ir = c.irregularity;
    if (ir.spectrum == "none") return;
    const auto& t = s.track;
    geometry::SynthesisOptions o = irregularity_synthesis(ir);
    // Two steps beyond the track end so that profile_at never leaves the samples; at least one
    // longest wavelength so that the band fits in one period.
    o.length = std::max(std::ceil(t.length() / o.step + 2) * o.step, o.lambda_max);
    geometry::Synthesis syn;
    try {
        syn = geometry::synthesise(geometry::spectrum_by_name(ir.spectrum), o);
    } catch (const std::invalid_argument& e) {
        // The key behind the refusal: the sample budget is the length (at least band_max) over the
        // step; the band's own checks are about band_min against the step and the length.
        const bool size = o.length / o.step > 1e7;
        const char* key = !size                       ? "irregularity.band_min"
                          : o.lambda_max > t.length() ? "irregularity.band_max"
                                                      : "irregularity.step";
        throw CaseError(c.where(key) + e.what());
    }
    auto prof = std::make_shared<const geometry::Profile>(std::move(syn.profile));
    const double scale = ir.scale;
    s.irr.profiles.push_back(
        [prof, scale](double x) { return scale * geometry::profile_at(*prof, x); });
    const double le_irr = t.spacing / t.elements_per_bay;
    if (le_irr > o.lambda_min / 8)
        s.warnings.push_back("element length " + std::to_string(le_irr) +
                             " m is more than 1/8 of irregularity.band_min " +
                             std::to_string(o.lambda_min) + " m; raise track.elements_per_bay");
}

// The measured profile under the wheels: the section from the offset on, x track = xc + offset + s.
void add_measured_profile(const Case& c, double xc, std::shared_ptr<const MeasuredProfile> m,
                          RunSetup& s) {
    const double x0 = xc + c.profile.offset;
    s.irr.profiles.push_back([m, x0](double x) { return m->at(x - x0); });
    for (const auto& n : m->notes) s.notes.push_back("profile: " + n);
    s.warnings.insert(s.warnings.end(), m->warnings.begin(), m->warnings.end());
}

// Critical speed of the track (beam on Winkler with the rail and sleeper masses smeared). A
// continuous foundation has its own modulus and no sleeper mass.
void check_speed(const Case& c, RunSetup& s) {
    const auto& t = s.track;
    const auto nominal = build_support(c);
    const double k = t.continuous() ? t.continuous_k : nominal.total_k() / t.spacing;
    const double mbar = t.rail.mass + (t.continuous() ? 0.0 : nominal.sleeper_m / t.spacing);
    // On a slab: the rail and slab as one beam with their masses on the slab's foundation.
    const double vcr = t.on_slab() ? fem::critical_speed(t.slab.k, t.rail.EI() + t.slab.EI,
                                                         t.rail.mass + t.slab.mass)
                                   : fem::critical_speed(k, t.rail.EI(), mbar);
    if (s.speed >= vcr) {
        std::ostringstream m;
        m << c.where("vehicle.speed") << "the speed is at or above the track's critical speed "
          << vcr << " m/s (" << vcr * 3.6 << " km/h) = (4 k EI / m^2)^(1/4); the model does not "
          << "hold there";
        throw CaseError(m.str());
    }
    if (s.speed > 0.7 * vcr)
        s.warnings.push_back("speed is " + std::to_string(s.speed / vcr) +
                             " of the critical speed; expect strong track resonance");
}

// Time step: the contact resonance of the lightest unsprung mass on the Hertz spring, and the
// rail's pinned-pinned mode; the load should also not skip elements.
void time_step(const Case& c, RunSetup& s) {
    const auto& t = s.track;
    double mu = 1e300;
    for (const auto& w : s.veh.wheels)
        if (w.dof >= 0) mu = std::min(mu, s.veh.M(w.dof, w.dof));
    const double P0 = s.static_loads.maxCoeff();
    const double kH = s.law.kind == vehicle::ContactLaw::Kind::Linear
                          ? s.law.k_lin
                          : vehicle::hertz_linear_stiffness(s.law.C_H, P0);
    const auto f =
        solver::step_frequencies(kH, mu < 1e299 ? mu : 0.0, t.rail.EI(), t.rail.mass, t.spacing);
    const double le = t.spacing / t.elements_per_bay;
    const double dt_auto = solver::auto_time_step(f, le, s.speed);
    s.dt = c.solver.dt.value_or(dt_auto);
    if (f.contact > 0 && s.dt > 1 / (4 * f.contact)) {
        std::ostringstream m;
        m << c.where("solver.dt") << "the time step is too large: the contact resonance is at "
          << f.contact << " Hz, so dt must be below 1/(4 f) = " << 1 / (4 * f.contact)
          << " s (auto gives " << dt_auto << " s)";
        throw CaseError(m.str());
    }
    if (s.dt > 1 / (10 * f.max()))
        s.warnings.push_back("dt = " + std::to_string(s.dt) + " s resolves " +
                             std::to_string(f.max()) +
                             " Hz (contact / pinned-pinned) with fewer than 10 steps per period");
    const double lmin = s.irr.shortest_wavelength();
    if (le > lmin / 8)
        s.warnings.push_back("element length " + std::to_string(le) +
                             " m is more than 1/8 of the "
                             "shortest defect wavelength " +
                             std::to_string(lmin) + " m; raise track.elements_per_bay");
}

// The moving window: a stretch of homogeneous track around the vehicle, long enough on both
// sides for the response to have decayed (2 pi / beta: 0.2 %).
void moving_window(const Case& c, RunSetup& s) {
    if (c.solver.window != input::OnOff::on) return;
    if (s.method == input::SolverMethod::ida)
        throw CaseError(c.where("solver.window") + "the moving window works with "
                                                   "solver.method = newmark or hht, not ida");
    if (!c.track.override_.empty() || !c.track.ramp.empty())
        throw CaseError(c.where("solver.window") + "the moving window needs a homogeneous "
                                                   "track (no track.override / track.ramp)");
    const double beta = nominal_beta(c);
    const double ahead = c.solver.window_ahead.value_or(3 * std::numbers::pi / beta + 2);
    const double behind = c.solver.window_behind.value_or(6 * std::numbers::pi / beta + 5);
    for (auto [key, len] :
         {std::pair{"solver.window_ahead", ahead}, std::pair{"solver.window_behind", behind}})
        if (len < 2 * std::numbers::pi / beta) {
            std::ostringstream m;
            m << c.where(key)
              << "the window must reach at least 2 pi / beta = " << 2 * std::numbers::pi / beta
              << " m beyond the wheels, where the track's "
              << "response has decayed to 0.2 %";
            throw CaseError(m.str());
        }
    const double a = s.track.spacing, Lv = s.veh.length();
    s.window = true;
    s.window_track = s.track;
    s.window_origin = std::floor((s.x_start - Lv - behind) / a) * a;
    s.window_shift_at = s.x_start - s.window_origin + a;
    const int n = static_cast<int>(std::ceil((s.window_shift_at + ahead) / a)) + 1;
    s.window_track.sleepers = n;
    s.window_track.supports.assign(n, s.track.supports.front());
}

// pad.model = nonlinear: the static state of the track under the wheels at their start, whose
// tangent pad stiffnesses the run's matrices hold; the zone where Newmark applies the law.
void nonlinear_pads(const Case& c, RunSetup& s) {
    const auto law = pad_law(c);
    if (!law) return;
    if (c.solver.window == input::OnOff::on)
        throw CaseError(c.where("solver.window") +
                        "the moving window needs a homogeneous track, and a nonlinear pad's "
                        "stiffness changes with its load; give solver.window = off");
    std::vector<fem::AxleLoad> loads;
    for (std::size_t w = 0; w < s.veh.wheels.size(); ++w)
        loads.push_back(
            {s.x_start + s.veh.wheels[w].offset, s.static_loads[static_cast<Eigen::Index>(w)]});
    auto st = solve_nonlinear_pads(c, s.track, *law, loads);
    s.track = std::move(st.tangent_track);
    solver::NonlinearPads p{.law = *law, .k = {}, .zone = 0};
    for (const auto& sup : s.track.supports) p.k.push_back(sup.pad_k);
    // IDA applies every pad's law; Newmark within 2 pi / beta of a wheel by default, where the
    // static deflection has decayed to 0.2 % of its peak (docs/dynamics.md).
    p.zone = s.method == input::SolverMethod::ida
                 ? std::numeric_limits<double>::infinity()
                 : c.pad.zone.value_or(2 * std::numbers::pi / nominal_beta(c));
    s.pads = std::make_shared<const solver::NonlinearPads>(std::move(p));
}

} // namespace

RunSetup setup_run(const Case& c) {
    RunSetup s;
    s.veh = build_vehicle(c);
    if (!c.vehicle.speed)
        throw CaseError(c.file() + ": key 'vehicle.speed' is required for a dynamic run");
    s.speed = *c.vehicle.speed;
    s.static_loads = vehicle::static_wheel_loads(s.veh);
    contact_law(c, s);

    // The defect and the measured section (positions from the centre sleeper until the track
    // exists). Confined to the section (profile.ends = refuse), the run goes from the last wheel
    // at its start to the front wheel at its end.
    auto [d0, d1] = defect_span(c.defect);
    const double Lv = s.veh.length();
    std::shared_ptr<const MeasuredProfile> mp;
    if (!c.profile.file.empty()) {
        mp = std::make_shared<const MeasuredProfile>(load_measured_profile(c));
        const double p0 = c.profile.offset, p1 = p0 + mp->length;
        if (mp->taper <= 0 && c.defect.type != DefectType::none && (d0 < p0 || d1 > p1))
            throw CaseError(c.where("defect.position") + "the defect lies outside the measured "
                                                         "section (profile.ends = refuse)");
        if (mp->taper <= 0 && p1 - p0 <= Lv)
            throw CaseError(c.where("profile.file") + "the section (" + std::to_string(p1 - p0) +
                            " m) is not longer than the vehicle (" + std::to_string(Lv) +
                            " m); with profile.ends = refuse the run stays on it");
        d0 = c.defect.type == DefectType::none ? p0 : std::min(d0, p0);
        d1 = c.defect.type == DefectType::none ? p1 : std::max(d1, p1);
    }
    const bool confined = mp && mp->taper <= 0;
    if (confined)
        for (const char* k : {"run.before", "run.after"})
            if (c.source.origin(k) != "default")
                s.warnings.push_back(std::string(k) + " is not used: the run is confined to the "
                                                      "measured section (profile.ends = refuse)");
    const double start = confined ? d0 + Lv : d0 - c.run.before; // front wheel at t = 0
    const double finish = confined ? d1 : d1 + c.run.after + Lv; // front wheel at the end
    s.track = build_track(c, std::max(std::abs(start - Lv), std::abs(finish)));
    const double xc = centre_x(s.track);
    s.x_start = xc + start;
    s.defect_start = xc + d0;
    s.defect_end = xc + d1;
    s.t_end = (finish - start) / s.speed;
    check_on_track(c, s, d0, d1, finish);
    add_defect(c, xc, s.irr);
    if (mp) add_measured_profile(c, xc, mp, s);
    s.profile = mp;
    add_random_profile(c, s);
    check_speed(c, s);
    time_step(c, s);
    // The step count in double: a speed of 1e-6 m/s or dt = 1e-12 s must be refused, not run.
    if (const double steps = s.t_end / s.dt;
        !(steps <= static_cast<double>(c.solver.step_budget))) {
        std::ostringstream m;
        m << c.where(c.solver.dt ? "solver.dt" : "vehicle.speed") << "the run needs " << steps
          << " time steps (" << s.t_end << " s of travel at " << s.speed << " m/s, dt = " << s.dt
          << " s): more than the budget solver.step_budget = " << c.solver.step_budget
          << "; raise it (--set solver.step_budget=N) if this run is intended";
        throw CaseError(m.str());
    }
    s.method = c.solver.method;
    nonlinear_pads(c, s);
    if (c.pad.model != input::PadModel::nonlinear) s.pad_clamp = c.pad.clamping_force;
    moving_window(c, s);
    return s;
}

} // namespace trackdyn::study
