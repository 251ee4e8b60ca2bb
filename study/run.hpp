#pragma once
// `trackdyn run`: a vehicle over the track at speed, integrated in time.
#include "fem/track.hpp"
#include "geometry/defects.hpp"
#include "input/case.hpp"
#include "solver/local_pads.hpp"
#include "vehicle/contact.hpp"
#include "vehicle/vehicle.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace trackdyn::study {

using input::Case;
using input::CaseError;

struct MeasuredProfile; // study/measured_profile.hpp

// The vehicle of the case (study/vehicle_build.cpp): throws CaseError naming a key the model needs.
vehicle::Vehicle build_vehicle(const Case& c);

struct RunSetup {
    fem::TrackSpec track; // the route (positions, the centre sleeper, envelopes)
    // With solver.window = on: the moving window that is integrated instead of the route.
    bool window = false;
    fem::TrackSpec window_track;
    double window_origin = 0;   // route x of the window's first sleeper at t = 0 [m]
    double window_shift_at = 0; // window x of the front wheel at which the window moves on [m]
    vehicle::Vehicle veh;
    vehicle::ContactLaw law;
    geometry::Irregularity irr;
    Eigen::VectorXd static_loads; // per wheel [N]
    double speed = 0, x_start = 0, t_end = 0, dt = 0;
    double defect_start = 0, defect_end = 0; // track x [m]
    input::SolverMethod method{};
    std::vector<std::string> warnings;
    std::vector<std::string> notes; // what was done to the input (a measured record's gaps, ...)
    std::shared_ptr<const MeasuredProfile> profile; // [profile], or null
    // pad.model = nonlinear: the pads' law, their matrix stiffness (the tangent at the static
    // state, which `track` holds) and the zone; null otherwise (docs/dynamics.md).
    std::shared_ptr<const solver::NonlinearPads> pads;
    // A linear pad's pad.clamping_force [N]: the tension a rail seat takes, beyond the rail's
    // dead load, before it opens (the pad-tension warning); empty when the case does not give it.
    std::optional<double> pad_clamp;
};
// Validates the case for a dynamic run and derives everything (track length, run length, time
// step); throws CaseError with the key, value and what was expected (study/run_setup.cpp).
RunSetup setup_run(const Case& c);

struct ContactLoss {
    int wheel;
    double x_start, x_end, duration;
};

// The whole model at one instant, for ParaView (`trackdyn run --vtk`, app/vtk.cpp writes it): x
// [m] from the centre sleeper, displacements downward positive, spring forces positive in
// compression (docs/conventions.md). Per rail node, per sleeper of the integrated model (none on a
// continuous foundation), per ballast mass (where the stacks have one), per wheel.
struct Snapshot {
    double t = 0;                                             // [s]
    std::vector<double> rail_x, rail_w, rail_M;               // [m], [m], sagging + [N m]
    std::vector<double> sleeper_x, sleeper_w, rail_seat_w;    // the rail at the seat [m]
    std::vector<double> seat_force, ballast_force;            // [N]
    std::vector<double> ballast_x, ballast_w, subgrade_force; // the ballast masses
    std::vector<double> wheel_x, wheel_z, wheel_F,
        wheel_rail_w; // wheel z, contact force, rail under it
};

struct RunResult {
    RunSetup setup;
    int dofs = 0;
    long steps = 0;
    std::map<std::string, long> statistics;
    std::vector<std::string> columns;        // time-series column names, units in the names
    std::vector<std::vector<double>> series; // rows of the time series
    std::vector<int> force_column;           // per wheel: its contact-force column in `series`
    struct Env {
        double pad_max = -1e300, pad_min = 1e300, bal_max = -1e300, bal_min = 1e300;
        double w_max = -1e300, w_min = 1e300, M_max = -1e300, M_min = 1e300;
    };
    std::vector<Env> envelope; // per sleeper
    std::vector<double> F_max, F_min;
    std::vector<ContactLoss> losses;
    // Snapshots every snapshot_interval (0: none were asked for) from t = 0.
    double snapshot_interval = 0;
    std::vector<Snapshot> snapshots;
    double seat_static_max = 0;
    double w_wheel_max = -1e300; // largest rail deflection under a wheel [m], down +
    bool partial = false;        // the run stopped early (divergence); results up to that time
    std::string failure;
    // The start (study/recorder.cpp, docs/dynamics.md "Start and settling"): the run has settled
    // once every wheel's contact force (a moving force: the rail deflection under it) repeats
    // itself one sleeper bay later to within settling_tolerance of its static value, and keeps
    // doing so until the first wheel reaches the defect. The maxima (F_max, F_min, envelope)
    // are taken from the settling time on (from t = 0 when the run does not settle before the
    // defect: then add_run_warnings warns); contact losses are reported from the start.
    bool settling_checked = false; // false: an irregularity profile covers the whole run
    bool settled = false;          // settled before the first wheel reached the defect
    double settling_time = 0;      // [s] from the start; the maxima start here
    double settling_distance = 0;  // [m] travelled by then
    double settling_check_end = 0; // [s] the first wheel at the defect (t_end without one)
    // Range warnings of the run (model validity), printed and in summary.json "warnings" beside
    // setup.warnings (study/run.cpp).
    std::vector<std::string> warnings;
    // With partial: where the run stopped (the integrator's time [s] and step) and the quantity
    // that diverged, as words ("non-finite rail velocity (DOF 12)").
    double failure_time = 0;
    long failure_step = 0;
    std::string failure_quantity;
    // Nonlinear pads: the largest correction force left out beyond the zone over the run [N]
    // (0 with IDA, which applies every pad's law), and where and when it occurred.
    double pad_left_out = 0, pad_left_out_t = 0;
};

// Relative tolerance of the settling test: 0.1 % of the static wheel load (a moving force: of its
// static rail deflection).
inline constexpr double settling_tolerance = 1e-3;

// Progress of a run: called after every step k of n with the simulated time and the end time [s].
// Returning false stops the run: run_dynamic then throws RunCancelled (an interrupt, not a result).
using Progress = std::function<bool(long k, long n, double t, double t_end)>;

// A run stopped by its Progress callback.
class RunCancelled : public std::runtime_error {
public:
    RunCancelled() : std::runtime_error("the run was cancelled") {}
};

// What the recorder looks at in every step (study/recorder.cpp, docs/dynamics.md "What a run
// records at every step"): the per-sleeper envelopes near the wheels at every step and at all
// sleepers at a coarse interval (near_wheels, what every command runs), or all sleepers at every
// step (everything: the reference the tests compare with).
enum class Recording { near_wheels, everything };

// The dynamic run (study/run.cpp). A run that diverges returns what it has with partial = true.
// snapshot_interval > 0 [s]: RunResult::snapshots at t = 0 and at the first step on or after
// every multiple of it; it must be at least the time step (CaseError otherwise, and when the
// snapshots with the time series would exceed the memory budget).
RunResult run_dynamic(const Case& c, const Progress& progress = {}, double snapshot_interval = 0,
                      Recording recording = Recording::near_wheels);

// Adds the run's range warnings to r.warnings (study/run_warnings.cpp): a pad or the ballast in
// tension (how much and where), contact loss, a track without damping, a start transient not
// decayed before the defect. run_dynamic calls it.
void add_run_warnings(const Case& c, RunResult& r);

// The envelope columns of envelope.csv, declared once: name (unit in the name) and value.
struct EnvelopeColumn {
    const char* name;
    double (*value)(const RunResult::Env& e, double bearing_area, double W_foot);
};
const std::vector<EnvelopeColumn>& envelope_columns();

} // namespace trackdyn::study
