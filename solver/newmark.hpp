#pragma once
// Newmark / HHT-alpha integration of the coupled vehicle-track system with the factor-once
// scheme: the effective track matrix A = a0 M + (1 + alpha)(a1 C + K) is factorised once; each
// contact force is a load at its moving contact point. Per step: one solve with W + 1 right-hand
// sides (the contact-free state x0 and z_w = A^-1 N_w), then Newton on the W contact forces with
// u = x0 + (1 + alpha) sum F_w z_w. No re-assembly, no refactorisation.
#include "solver/coupled.hpp"
#include "solver/integrator.hpp"
#include "solver/newmark_scheme.hpp"

#include <Eigen/SparseCholesky>
#include <stdexcept>

namespace trackdyn::solver {

struct NewmarkOptions {
    double dt = 1e-4;   // [s]
    double alpha = 0;   // HHT alpha in [-1/3, 0]; 0: plain Newmark
    double gamma = 0.5; // used when alpha == 0
    double beta = 0.25; // used when alpha == 0
    int newton_max = 50;
    double newton_tol = 1e-10; // relative to the largest static wheel load
    // HHT: beta = (1 - alpha)^2 / 4, gamma = (1 - 2 alpha) / 2.
    static NewmarkOptions hht(double dt, double alpha);
};

class Newmark : public Integrator {
public:
    Newmark(const CoupledModel& model, const NewmarkOptions& opt);
    void start(const State& s) override; // usually static_equilibrium(model, 0)
    void step() override;                // advances by dt; throws DivergenceError
    const State& state() const override { return s_; }
    std::string name() const override { return o_.alpha != 0 ? "hht" : "newmark"; }
    std::map<std::string, long> statistics() const override {
        return {{"steps", step_}, {"newton_iterations", newton_total_}};
    }
    long steps() const { return step_; }
    int newton_iterations() const { return newton_last_; }

private:
    const CoupledModel* m_;
    NewmarkOptions o_;
    NewmarkCoefficients k_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
        track_;
    Eigen::MatrixXd vehicle_inv_; // A_v^-1
    Eigen::MatrixXd Y_;           // A_v^-1 (-E)
    State s_;
    Eigen::VectorXd f_prev_; // track load vector of the previous step (HHT)
    Eigen::MatrixXd rhs_, sol_;
    long step_ = 0;
    int newton_last_ = 0;
    long newton_total_ = 0;
    double force_scale_ = 1;
};

} // namespace trackdyn::solver
