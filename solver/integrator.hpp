#pragma once
// The contract between the run loop and an integrator of the coupled system (CoupledModel).
#include "solver/coupled.hpp"

#include <map>
#include <string>

namespace trackdyn::solver {

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual void start(const State& s) = 0; // from a consistent state (static equilibrium)
    // Advances the state by one output step dt; throws DivergenceError (solver/newmark.hpp) with
    // the time, step and quantity when the run cannot go on.
    virtual void step() = 0;
    virtual const State& state() const = 0;
    virtual std::string name() const = 0;
    // Counters for the summary (steps, residual evaluations, ...).
    virtual std::map<std::string, long> statistics() const = 0;
};

} // namespace trackdyn::solver
