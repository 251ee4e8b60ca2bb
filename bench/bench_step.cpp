// trackdyn's stepping benchmarks. Every figure is per step and per DOF, so that sizes compare;
// baselines (the triangular-solve floor, the naive re-assemble-and-refactorise scheme) are measured
// in the same run so that every claim is a ratio. Run: bench/run.sh (writes JSON).
#include "fem/block_operator.hpp"
#include "fem/track.hpp"
#include "geometry/defects.hpp"
#include "input/case_file.hpp"
#include "solver/banded.hpp"
#include "solver/coupled.hpp"
#include "solver/fp_env.hpp"
#include "solver/newmark.hpp"
#include "solver/pad_statics.hpp"
#include "study/run.hpp"
#include "vehicle/vehicle.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <benchmark/benchmark.h>
#include <cmath>
#include <memory>
#include <omp.h>
#include <string>
#include <vector>

namespace td = trackdyn;

namespace {

// The paper's NBS track per rail seat (cases/paper_nbs.ini), `sleepers` long, 4 elements per bay.
td::fem::TrackSpec paper_track(int sleepers) {
    td::fem::TrackSpec t;
    t.rail.I = 3055e-8;
    t.spacing = 0.6;
    t.sleepers = sleepers;
    t.elements_per_bay = 4;
    td::fem::SupportStack s;
    s.rail_k = 75000e6;
    s.pad_k = 49.62e6;
    s.pad_c = 75e3;
    s.sleeper_m = 145;
    s.sleeper_k = 13500e6;
    s.ballast_k = 380e6;
    s.ballast_c = 58.8e3;
    s.subgrade_k = 114e6;
    s.subgrade_c = 31.15e3;
    t.supports.assign(sleepers, s);
    return t;
}

// Sleepers for about n DOF: 9 DOF per bay (4 nodes x 2 + 1 sleeper).
int sleepers_for(long n) {
    return static_cast<int>(n / 9) + 1;
}

enum class Veh { Force, Hertz, HalfCar, Train };

td::vehicle::Vehicle make_vehicle(Veh v) {
    using namespace td::vehicle;
    HalfCar h;
    h.m_body = 16000, h.I_body = 0.985e6, h.m_bogie = 1307.5, h.I_bogie = 738, h.m_wheel = 906.5;
    h.k1 = 1.22e6, h.c1 = 4e3, h.k2 = 0.43e6, h.c2 = 20e3, h.bogie_distance = 19,
    h.wheelbase = 2.56;
    switch (v) {
    case Veh::Force:
        return moving_force(112.5e3);
    case Veh::Hertz:
        return unsprung_mass(1000, 112.5e3 - 1000 * g0);
    case Veh::HalfCar:
        return half_car(h);
    case Veh::Train:
        return train({half_car(h), half_car(h), half_car(h)}, {5, 5});
    }
    return {};
}

struct Case {
    td::fem::TrackModel track;
    td::solver::CoupledModel model;
    Case(long n, Veh v)
        : track(paper_track(sleepers_for(n))),
          model(track, make_vehicle(v), {}, cosine_dip(track), 55.0, start_x(track, v)) {}
    static double start_x(const td::fem::TrackModel& t, Veh v) {
        return std::max(t.spec().length() * 0.5, make_vehicle(v).length() + 10.0);
    }
    static td::geometry::Irregularity cosine_dip(const td::fem::TrackModel& t) {
        td::geometry::Irregularity irr;
        irr.dips.push_back({t.spec().length() * 0.5 + 1.0, 3.75, 1e-3});
        return irr;
    }
};

void per_dof(benchmark::State& st, long n) {
    st.counters["dofs"] = static_cast<double>(n);
    st.counters["s_per_dof_step"] =
        benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

void BM_Floor(benchmark::State& st) {
    // One forward and one backward substitution with the effective matrix's factor: the floor.
    Case c(st.range(0), Veh::Force);
    const auto& s = c.model.system();
    const double dt = 3.5e-5;
    td::solver::NewmarkCoefficients k(dt, 0.5, 0.25, 0);
    Eigen::SparseMatrix<double> A = k.c0 * s.M + k.c1 * s.C + s.K;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> f(
        A);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows()), x;
    const td::solver::FlushDenormals ftz;
    for (auto _ : st) {
        x = f.solve(b);
        benchmark::DoNotOptimize(x.data());
    }
    per_dof(st, A.rows());
}

// The same floor with trackdyn's banded kernel: the twisted order the integrator uses (two
// substitution chains at once), or with BM_FloorBandedStandard the standard order (one chain).
void floor_banded(benchmark::State& st, td::solver::BandedLDLT::Order order) {
    Case c(st.range(0), Veh::Force);
    const auto& s = c.model.system();
    td::solver::NewmarkCoefficients k(3.5e-5, 0.5, 0.25, 0);
    Eigen::SparseMatrix<double> A = k.c0 * s.M + k.c1 * s.C + s.K;
    td::solver::BandedLDLT f(A, order);
    if (f.order() != order) st.SkipWithError("the banded factor fell back to another order");
    Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
    const Eigen::Index mid = x.size() / 2;
    const td::solver::FlushDenormals ftz; // as the stepping runs
    for (auto _ : st) {
        f.solve_in_place(x.data());
        benchmark::DoNotOptimize(x.data());
        // Each solve shrinks x by about 1e-9: start again from ones before it underflows (an O(1)
        // check; the refill, once in about 30 solves, is part of the figure).
        if (std::abs(x[mid]) < 1e-200) x.setOnes();
    }
    per_dof(st, A.rows());
}
void BM_FloorBanded(benchmark::State& st) {
    floor_banded(st, td::solver::BandedLDLT::Order::Twisted);
}
void BM_FloorBandedStandard(benchmark::State& st) {
    floor_banded(st, td::solver::BandedLDLT::Order::Standard);
}
// The SPIKE order: eight partitions' chains at once, one per SIMD lane (solver/banded_spike.hpp).
void BM_FloorSpike(benchmark::State& st) {
    floor_banded(st, td::solver::BandedLDLT::Order::Spike);
}

// The right-hand side's products r = M x + C z alone (fem::SumOperator, one pass): range(1) = 1 on
// the benchmarks' track of equal bays (the rail-seat kernel), 0 on the same track with one
// sleeper's pad damping changed (the general path: the chain, then the link lists).
void BM_ProductsMC(benchmark::State& st) {
    auto spec = paper_track(sleepers_for(st.range(0)));
    if (st.range(1) == 0) spec.supports[spec.sleepers / 2].pad_c *= 1.5;
    const td::fem::TrackModel track(spec);
    const td::fem::BlockOperator M(track, td::fem::Matrix::M), C(track, td::fem::Matrix::C);
    const td::fem::SumOperator MC(M, C);
    if (MC.uniform() != (st.range(1) != 0)) st.SkipWithError("unexpected operator path");
    const int n = track.dofs();
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -3, 5).array().cos();
    const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(n, -2, 7).array().sin();
    Eigen::VectorXd y(n);
    for (auto _ : st) {
        if (MC.uniform()) {
            MC.apply(x.data(), z.data(), y.data());
        } else { // what Newmark::step does below blocked_from
            M.apply(x.data(), y.data());
            C.apply_add(z.data(), y.data());
        }
        benchmark::DoNotOptimize(y.data());
        benchmark::ClobberMemory();
    }
    per_dof(st, n);
}

void BM_Assembly(benchmark::State& st) {
    Case c(st.range(0), Veh::Force);
    for (auto _ : st) {
        auto sys = td::fem::assemble_sparse(c.track);
        benchmark::DoNotOptimize(sys.K.valuePtr());
    }
    per_dof(st, c.track.dofs());
}

void BM_Factorisation(benchmark::State& st) {
    Case c(st.range(0), Veh::Force);
    const auto& s = c.model.system();
    td::solver::NewmarkCoefficients k(3.5e-5, 0.5, 0.25, 0);
    Eigen::SparseMatrix<double> A = k.c0 * s.M + k.c1 * s.C + s.K;
    for (auto _ : st) {
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower,
                              Eigen::NaturalOrdering<int>>
            f(A);
        benchmark::DoNotOptimize(f.vectorD().data());
    }
    per_dof(st, A.rows());
}

// A run as `trackdyn run` makes one: from the static equilibrium of the whole (long) track, whose
// deflection decays into subnormal numbers far from the wheel, restarted from it every 1,000 steps
// (35 ms, 1.9 m of travel) so that every figure averages the same first steps of a run, whatever
// the number of iterations. range(1): flush-to-zero on (1, the default) or off (0, IEEE
// subnormals). Newmark's own banded order (the SPIKE order, NewmarkOptions::banded_order) unless
// Twisted: BM_StepTwisted, the twisted order's step, for the comparison in bench/RESULTS.md.
constexpr long restart_every = 1000;

template <Veh V, bool Twisted = false> void BM_Step(benchmark::State& st) {
    Case c(st.range(0), V);
    td::solver::NewmarkOptions o;
    o.dt = 3.5e-5;
    o.flush_denormals = st.range(1) != 0;
    if (Twisted) o.banded_order = td::solver::BandedLDLT::Order::Twisted;
    td::solver::Newmark nm(c.model, o);
    const auto s0 = td::solver::static_equilibrium(c.model, 0);
    nm.start(s0);
    const double end = c.track.spec().length() - 10; // restart before the front wheel runs off
    for (auto _ : st) {
        nm.step();
        if (nm.steps() == restart_every || c.model.wheel_x(0, nm.state().t) > end) {
            st.PauseTiming();
            nm.start(s0);
            st.ResumeTiming();
        }
    }
    per_dof(st, c.track.dofs());
}

// BM_Step/hertz with the nonlinear W 14 pad of cases/pad_nonlinear.ini (docs/dynamics.md,
// "Nonlinear rail pads"): the matrices at the static state's tangents, the pads' curve solved in
// the contact Newton within 2 pi / beta of the wheel. Against BM_Step/hertz/N/1 (linear pads).
void BM_StepPads(benchmark::State& st) {
    const td::fem::PadLaw law({{0, 0}, {18e3, 0.3705e-3}, {68e3, 1.2038e-3}}, 20e3);
    auto spec = paper_track(sleepers_for(st.range(0)));
    for (auto& s : spec.supports) s.rail_k = td::fem::rigid;
    const auto veh = make_vehicle(Veh::Hertz);
    const double x0 = std::max(spec.length() * 0.5, 10.0);
    const auto ps =
        td::solver::solve_static_pads(spec, law, {{x0, td::vehicle::static_wheel_loads(veh)[0]}});
    const td::fem::TrackModel track(ps.tangent_track);
    td::geometry::Irregularity irr;
    irr.dips.push_back({spec.length() * 0.5 + 1.0, 3.75, 1e-3});
    td::solver::CoupledModel model(track, veh, {}, irr, 55.0, x0);
    // 2 pi / beta with the stack in the clamped state (Winkler modulus per metre of rail).
    auto s0k = spec.supports.front();
    s0k.pad_k = law.seat_tangent(0);
    const double k = s0k.total_k() / spec.spacing;
    const double zone = 2 * 3.141592653589793 / std::pow(k / (4 * spec.rail.EI()), 0.25);
    td::solver::NonlinearPads pads{.law = law, .k = {}, .zone = zone};
    for (const auto& s : ps.tangent_track.supports) pads.k.push_back(s.pad_k);
    model.set_pads(std::make_shared<const td::solver::NonlinearPads>(std::move(pads)));
    td::solver::NewmarkOptions o;
    o.dt = 3.5e-5;
    td::solver::Newmark nm(model, o);
    const auto start = td::solver::moving_start(model, 0);
    nm.start(start);
    const double end = spec.length() - 10;
    for (auto _ : st) {
        nm.step();
        if (nm.steps() == restart_every || model.wheel_x(0, nm.state().t) > end) {
            st.PauseTiming();
            nm.start(start);
            st.ResumeTiming();
        }
    }
    st.counters["zone_m"] = zone;
    per_dof(st, track.dofs());
}

// What a subnormal operand costs on this CPU, apart from the model: y = a x + b y + c over 64 Ki
// doubles (512 KiB, in the L2 cache) whose values stay normal (range(0) = 0: 1e-300) or subnormal
// (1: 1e-310), in IEEE mode (range(1) = 0) or with flush-to-zero and denormals-are-zero (1).
void BM_SubnormalKernel(benchmark::State& st) {
    const double x0 = st.range(0) != 0 ? 1e-310 : 1e-300;
    const long n = 1 << 16;
    std::vector<double> x(n, x0), y(n, x0);
    const td::solver::FlushDenormals ftz(st.range(1) != 0);
    const double a = 0.5, b = 0.25;
    for (auto _ : st) {
        for (long i = 0; i < n; ++i) y[i] = a * x[i] + b * y[i] + x0;
        benchmark::DoNotOptimize(y.data());
        benchmark::ClobberMemory();
    }
    st.counters["s_per_element"] =
        benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

// As several peers do: re-assemble and refactorise every step, then one solve. Two variants:
// with a general sparse LU (what a call like scipy's spsolve does: SuperLU with COLAMD), and with
// the best library factorisation for this matrix (Eigen's LDL^T in the natural banded order).
void BM_NaiveStepLU(benchmark::State& st) {
    Case c(st.range(0), Veh::Force);
    td::solver::NewmarkCoefficients k(3.5e-5, 0.5, 0.25, 0);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(c.track.dofs()), x;
    for (auto _ : st) {
        auto s = td::fem::assemble_sparse(c.track);
        Eigen::SparseMatrix<double> A = k.c0 * s.M + k.c1 * s.C + s.K;
        Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> f(A);
        x = f.solve(b + s.M * b + s.C * b);
        benchmark::DoNotOptimize(x.data());
    }
    per_dof(st, c.track.dofs());
}

void BM_NaiveStep(benchmark::State& st) {
    Case c(st.range(0), Veh::Force);
    td::solver::NewmarkCoefficients k(3.5e-5, 0.5, 0.25, 0);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(c.track.dofs()), x;
    for (auto _ : st) {
        auto s = td::fem::assemble_sparse(c.track);
        Eigen::SparseMatrix<double> A = k.c0 * s.M + k.c1 * s.C + s.K;
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower,
                              Eigen::NaturalOrdering<int>>
            f(A);
        x = f.solve(b + s.M * b + s.C * b);
        benchmark::DoNotOptimize(x.data());
    }
    per_dof(st, c.track.dofs());
}

// Long routes: the full-length model of a route of L metres against the moving window over it.
// Time per step must not grow with L with the window; memory is reported as the model's bytes.
void BM_Route(benchmark::State& st) {
    const double L = static_cast<double>(st.range(0));
    const bool window = st.range(1) != 0;
    const int route_sleepers = static_cast<int>(L / 0.6) + 1;
    const int sleepers = window ? 54 : route_sleepers; // the window of cases/paper_dynamic.ini
    td::fem::TrackModel track(paper_track(sleepers));
    td::geometry::Irregularity irr;
    // A defect every 50 m along the route, so that the wheel keeps working.
    for (double x = 25; x < L; x += 50) irr.dips.push_back({x, 3.75, 1e-3});
    const double x0 = window ? 20.0 : 20.0; // front wheel 20 m from the route start
    td::solver::CoupledModel model(track, make_vehicle(Veh::Hertz), {}, irr, 55.0, x0);
    td::solver::NewmarkOptions o;
    o.dt = 3.5e-5;
    if (window) {
        o.window_origin = 0;
        o.window_shift_at = x0 + 0.6;
    }
    td::solver::Newmark nm(model, o);
    const auto s0 = td::solver::static_equilibrium(model, 0, 0);
    nm.start(s0);
    for (auto _ : st) {
        nm.step();
        if (model.wheel_x(0, nm.state().t) > L - 10) { // a full model's route ends
            st.PauseTiming();
            nm.start(s0);
            st.ResumeTiming();
        }
    }
    const double n = track.dofs();
    st.counters["dofs"] = n;
    // Banded factor (p + 1 per row), state and work vectors (about 11); the influence columns are
    // kept over their significant range only (a few hundred doubles each), left out here.
    st.counters["model_MB"] = n * (nm.factor().bandwidth() + 1 + 11) * 8 / 1e6;
    st.counters["s_per_step"] = benchmark::Counter(
        1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// A whole `trackdyn run` of the paper's case (integration and output recording), and the same
// with IDA: seconds of computing per simulated second, and the peak contact force of each so
// that their accuracy can be compared (equal to 0.1 %).
void BM_PaperRun(benchmark::State& st) {
    const bool ida = st.range(0) != 0;
    std::vector<std::string> sets;
    if (ida) sets.push_back("solver.method=ida");
    const auto cv = td::input::CaseValues::load(
        std::string(TRACKDYN_SOURCE_DIR) + "/cases/paper_dynamic.ini", sets);
    double peak = 0, sim = 0;
    long steps = 0;
    for (auto _ : st) {
        const auto r = td::study::run_dynamic(td::input::to_case(cv));
        peak = r.F_max[0];
        sim = r.setup.t_end;
        steps = r.steps;
    }
    st.counters["peak_N"] = peak;
    st.counters["steps"] = static_cast<double>(steps);
    st.counters["s_per_sim_s"] = benchmark::Counter(
        sim, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// A whole `trackdyn run` against its stepping alone, in the same binary: range(0) the case
// (0: cases/paper_dynamic.ini, 1: cases/sweep_montecarlo.ini, 2: cases/halfcar_dip.ini),
// range(1) 0 for the stepping
// alone (the model, integrator, start and steps of run_dynamic, no recorder), 1 for the whole
// run_dynamic (setup, static seat load, recording), 2 for the same recording every sleeper at
// every step (study::Recording::everything). ns per DOF-step of CPU time; the ratio of the whole
// run to the stepping is what recording costs.
void BM_Run(benchmark::State& st) {
    // The paper's case (one wheel), the Monte Carlo case (a random profile: no settling test)
    // and the half car (two wheels: two near ranges and a loaded element each).
    const char* file = st.range(0) == 0   ? "paper_dynamic.ini"
                       : st.range(0) == 1 ? "sweep_montecarlo.ini"
                                          : "halfcar_dip.ini";
    const bool whole = st.range(1) != 0;
    const auto rec =
        st.range(1) == 2 ? td::study::Recording::everything : td::study::Recording::near_wheels;
    const auto c = td::input::to_case(
        td::input::CaseValues::load(std::string(TRACKDYN_SOURCE_DIR) + "/cases/" + file));
    const auto s = td::study::setup_run(c);
    const td::fem::TrackModel tm(s.track);
    const long nsteps = static_cast<long>(std::ceil(s.t_end / s.dt - 1e-9));
    long dofs = tm.dofs();
    for (auto _ : st) {
        if (whole) {
            const auto r = td::study::run_dynamic(c, {}, 0, rec);
            benchmark::DoNotOptimize(r.F_max.data());
            dofs = r.dofs;
            continue;
        }
        const td::solver::CoupledModel model(tm, s.veh, s.law, s.irr, s.speed, s.x_start);
        td::solver::NewmarkOptions o;
        o.dt = s.dt;
        o.gamma = c.solver.gamma;
        o.beta = c.solver.beta;
        td::solver::Newmark nm(model, o);
        nm.start(td::solver::moving_start(model, 0, 0.0));
        for (long k = 1; k <= nsteps; ++k) nm.step();
        benchmark::DoNotOptimize(nm.state().F.data());
    }
    st.counters["dofs"] = static_cast<double>(dofs);
    st.counters["steps"] = static_cast<double>(nsteps);
    st.counters["s_per_dof_step"] = benchmark::Counter(
        static_cast<double>(dofs * nsteps),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Throughput of independent cases (a sweep): 1 thread against 2, side by side.
void BM_Throughput(benchmark::State& st) {
    const int threads = static_cast<int>(st.range(0));
    const auto cv =
        td::input::CaseValues::load(std::string(TRACKDYN_SOURCE_DIR) + "/cases/paper_dynamic.ini");
    const int cases = 8;
    for (auto _ : st) {
#pragma omp parallel for num_threads(threads) schedule(dynamic)
        for (int c = 0; c < cases; ++c) {
            const auto r = td::study::run_dynamic(td::input::to_case(cv));
            benchmark::DoNotOptimize(r.F_max.data());
        }
    }
    st.counters["cases_per_s"] =
        benchmark::Counter(cases, benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

#define SIZES Arg(2000)->Arg(20000)->Arg(200000)->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_Floor)->SIZES;
BENCHMARK(BM_FloorBanded)->SIZES;
BENCHMARK(BM_FloorBandedStandard)->SIZES;
BENCHMARK(BM_FloorSpike)->SIZES;
BENCHMARK(BM_ProductsMC)
    ->Args({2000, 1})
    ->Args({2000, 0})
    ->Args({20000, 1})
    ->Args({20000, 0})
    ->Args({200000, 1})
    ->Args({200000, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Assembly)->SIZES;
BENCHMARK(BM_Factorisation)->SIZES;
#define STEP_SIZES(flush)                                                                          \
    Args({2000, flush})->Args({20000, flush})->Args({200000, flush})->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_Step<Veh::Force>)->Name("BM_Step/force")->STEP_SIZES(1);
BENCHMARK(BM_Step<Veh::Hertz>)->Name("BM_Step/hertz")->STEP_SIZES(1);
BENCHMARK(BM_Step<Veh::Hertz>)->Name("BM_Step/hertz")->STEP_SIZES(0);
BENCHMARK(BM_Step<Veh::Hertz, true>)->Name("BM_StepTwisted/hertz")->STEP_SIZES(1);
BENCHMARK(BM_Step<Veh::HalfCar>)->Name("BM_Step/halfcar")->STEP_SIZES(1);
// The size of ROSE's 7,011-DOF half-car case, for the comparison in bench/RESULTS.md.
BENCHMARK(BM_Step<Veh::HalfCar>)
    ->Name("BM_Step/halfcar")
    ->Args({7000, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step<Veh::Train>)->Name("BM_Step/train3")->STEP_SIZES(1);
BENCHMARK(BM_StepPads)->Arg(2000)->Arg(20000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SubnormalKernel)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1});
BENCHMARK(BM_NaiveStep)->Arg(2000)->Arg(20000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NaiveStepLU)->Arg(2000)->Arg(20000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Route)
    ->Args({100, 0})
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Run)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Throughput)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
