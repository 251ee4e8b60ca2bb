#pragma once
// The coupled vehicle-track system that both integrators (Newmark/HHT and IDA) see.
//
//   track:   M u'' + C u' + K u = sum_w F_w N_w(x_w(t))          (N_w: Hermite shape vector)
//   vehicle: Mv y'' + Cv y' + Kv y = g - E F
//   contact: F_w = h(delta_w),  delta_w = y_{dof(w)} - N_w(x_w)^T u - r(x_w)
// with x_w(t) = x_start + offset_w + V t, r the irregularity (positive down), h the contact law.
// Moving-force wheels have no DOF and a constant F_w. Everything positive downward.
#include "fem/track.hpp"
#include "geometry/defects.hpp"
#include "solver/local_pads.hpp"
#include "solver/statics.hpp"
#include "vehicle/contact.hpp"
#include "vehicle/vehicle.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace trackdyn::solver {

class CoupledModel {
public:
    CoupledModel(const fem::TrackModel& track, vehicle::Vehicle veh, vehicle::ContactLaw law,
                 geometry::Irregularity irr, double speed, double x_start);

    const fem::TrackModel& track() const { return *track_; }
    const fem::SparseSystem& system() const { return sys_; }
    const vehicle::Vehicle& vehicle() const { return veh_; }
    const vehicle::ContactLaw& law() const { return law_; }
    const geometry::Irregularity& irregularity() const { return irr_; }
    double speed() const { return speed_; }
    int wheels() const { return static_cast<int>(veh_.wheels.size()); }
    bool is_force(int w) const { return veh_.wheels[w].dof < 0; }
    double wheel_x(int w, double t) const { return x_start_ + veh_.wheels[w].offset + speed_ * t; }

    // Contact shape: the 4 rail DOFs under wheel w at time t and the shape vector.
    struct Shape {
        std::array<int, 4> dofs;
        fem::Vec4 n;
        double local = 0; // c_w: the loaded element's own flexibility at the contact point [m/N]
    };
    // `origin` [m]: where the model's x = 0 lies on the route (a moving window; 0 otherwise).
    Shape shape(int w, double t, double origin = 0) const;
    double rail_under(const Shape& s, const Eigen::VectorXd& u) const {
        double v = 0;
        for (int i = 0; i < 4; ++i) v += s.n[i] * u[s.dofs[i]];
        return v;
    }

    // The contact of a wheel whose penetration without its own element's local bending is
    // `d_free` [m]: solves F = h(d_free - c F) (unique: the left side rises, the right falls).
    // `slope` is dF/d(d_free) = h' / (1 + c h'); `delta` the penetration d_free - c F.
    struct Contact {
        double force, slope, delta;
    };
    Contact contact(const Shape& s, double d_free) const;

    // Nonlinear rail pads (solver/local_pads.hpp) on top of the track's linear matrices, or null.
    void set_pads(std::shared_ptr<const NonlinearPads> p) { pads_ = std::move(p); }
    const NonlinearPads* pads() const { return pads_.get(); }

private:
    const fem::TrackModel* track_;
    fem::SparseSystem sys_;
    vehicle::Vehicle veh_;
    vehicle::ContactLaw law_;
    geometry::Irregularity irr_;
    double speed_, x_start_;
    std::shared_ptr<const NonlinearPads> pads_;
};

struct State {
    double t = 0;
    Eigen::VectorXd u, v, a;   // track
    Eigen::VectorXd y, yv, ya; // vehicle
    Eigen::VectorXd F;         // contact force of each wheel [N]
    Eigen::VectorXd delta;     // penetration of each wheel [m] (0 for moving forces)
};

// Static equilibrium of vehicle and track at time t (no inertia, no damping), by Newton on the
// vehicle DOFs and contact forces with the track condensed to its flexibility at the wheels.
// Throws std::runtime_error when it does not converge (e.g. a wheel would hang in the air).
// `origin`: as for CoupledModel::shape (a moving window's initial position on the route).
// `track_load`: a fixed load on the track's DOFs besides the contact forces (downward +), or null.
State static_equilibrium(const CoupledModel& m, double t = 0, double origin = 0,
                         const Eigen::VectorXd* track_load = nullptr);
// The same with the factor of m.system().K given (one factor for the static solutions of a run).
State static_equilibrium(const CoupledModel& m, const StiffnessFactor& K, double t, double origin,
                         const Eigen::VectorXd* track_load = nullptr);

// The start of a run at speed: the static equilibrium at t carried along with the wheels. The
// track moves with the quasi-static moving-load field, v = d/dt K^-1 sum_w F_w N_w(x_w(t)) =
// V K^-1 sum_w F_w N_w'(x_w), and the acceleration is the consistent one, M a = sum_w F_w N_w -
// C v - K u. Starting at rest instead (v = 0) leaves the rail ahead of the wheel still where the
// moving field has it sinking, which launches free bending waves (docs/dynamics.md, "Start").
// Each wheel moves with its contact point: its velocity is the rail's under it (N^T v + V N'^T u
// and the loaded element's own bending) plus V r'(x_w), the irregularity's forward slope, so the
// penetration's rate is zero; the other vehicle DOFs follow the wheels as the static equilibrium
// does (K_ff yv_f = -K_fw yv_w) and the vehicle's acceleration is the consistent one,
// Mv ya = g - E F - Cv yv - Kv y (docs/dynamics.md, "Start and settling"). Massless DOFs (internal
// nodes of viscoelastic layers) take the velocity their own row C v + K u = 0 gives, and no
// acceleration; when that row has no damping v stays 0 everywhere. With nonlinear pads
// (CoupledModel::pads) the equilibrium is static_equilibrium_pads and the pads' correction forces
// are part of the acceleration's load.
State moving_start(const CoupledModel& m, double t = 0, double origin = 0);
// The same with the factor of m.system().K given: the same bits, without factorising K again.
State moving_start(const CoupledModel& m, const StiffnessFactor& K, double t, double origin);

} // namespace trackdyn::solver
