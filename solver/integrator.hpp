#pragma once
// The contract between the run loop and an integrator of the coupled system (CoupledModel).
#include "solver/coupled.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace trackdyn::solver {

// A run that cannot go on (a non-finite or exploding state, a Newton failure): the message names
// the time, the step and the quantity.
class DivergenceError : public std::runtime_error {
public:
    DivergenceError(const std::string& what, double t, long step)
        : std::runtime_error(what), t_(t), step_(step) {}
    double t() const { return t_; }
    long step() const { return step_; }

private:
    double t_;
    long step_;
};

// The first quantity of `s` that is non-finite or explodes, as words for a message ("non-finite
// rail velocity (DOF 12)", "rail displacement 1.3 m exceeds 1 m"); empty when the state is sound.
// Order: contact force, rail u/v/a, vehicle y/yv/ya, then |u| > max_rail_displacement [m] (a
// rail that moves a metre has left any physical regime: the run is exploding).
std::string state_problem(const State& s, double max_rail_displacement = 1.0);

// Throws DivergenceError "<integrator>: the integration diverged at t = T s (step N): <problem>"
// when state_problem(s) is not empty.
void check_state(const State& s, long step, const std::string& integrator);

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual void start(const State& s) = 0; // from a consistent state (static equilibrium)
    // Advances the state by one output step dt; throws DivergenceError with
    // the time, step and quantity when the run cannot go on.
    virtual void step() = 0;
    virtual const State& state() const = 0;
    virtual std::string name() const = 0;
    // Where the model's x = 0 lies on the route [m]: non-zero only for a moving window, whose state
    // vectors are then in window coordinates.
    virtual double origin() const { return 0; }
    // Counters for the summary (steps, residual evaluations, ...).
    virtual std::map<std::string, long> statistics() const = 0;
};

} // namespace trackdyn::solver
