// trackdyn's stepping benchmarks. Every figure is per step and per DOF, so that sizes compare;
// baselines (the triangular-solve floor, the naive re-assemble-and-refactorise scheme) are measured
// in the same run so that every claim is a ratio. Run: bench/run.sh (writes JSON).
#include "fem/track.hpp"
#include "geometry/defects.hpp"
#include "solver/banded.hpp"
#include "solver/coupled.hpp"
#include "solver/newmark.hpp"
#include "vehicle/vehicle.hpp"

#include <Eigen/SparseCholesky>
#include <benchmark/benchmark.h>
#include <memory>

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
          model(track, make_vehicle(v), {}, cosine_dip(track), 55.0, track.spec().length() * 0.5) {}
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
    for (auto _ : st) {
        x = f.solve(b);
        benchmark::DoNotOptimize(x.data());
    }
    per_dof(st, A.rows());
}

// The same floor with trackdyn's banded kernel (the one the integrator uses).
void BM_FloorBanded(benchmark::State& st) {
    Case c(st.range(0), Veh::Force);
    const auto& s = c.model.system();
    td::solver::NewmarkCoefficients k(3.5e-5, 0.5, 0.25, 0);
    Eigen::SparseMatrix<double> A = k.c0 * s.M + k.c1 * s.C + s.K;
    td::solver::BandedLDLT f(A);
    Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
    for (auto _ : st) {
        f.solve_in_place(x.data());
        benchmark::DoNotOptimize(x.data());
    }
    per_dof(st, A.rows());
}

// The right-hand side product of a step: y = M x + C z on the band.
void BM_RhsProduct(benchmark::State& st) {
    Case c(st.range(0), Veh::Force);
    const auto& s = c.model.system();
    const int p = td::solver::half_bandwidth(s.M + s.C + s.K);
    td::solver::BandedSym M(s.M, p), C(s.C, p);
    Eigen::VectorXd x = Eigen::VectorXd::Ones(s.M.rows()), z = x, y = x;
    for (auto _ : st) {
        td::solver::BandedSym::multiply2(M, x.data(), C, z.data(), y.data());
        benchmark::DoNotOptimize(y.data());
    }
    per_dof(st, s.M.rows());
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

template <Veh V> void BM_Step(benchmark::State& st) {
    Case c(st.range(0), V);
    td::solver::NewmarkOptions o;
    o.dt = 3.5e-5;
    td::solver::Newmark nm(c.model, o);
    nm.start(td::solver::static_equilibrium(c.model, 0));
    for (auto _ : st) nm.step();
    per_dof(st, c.track.dofs());
}

void BM_NaiveStep(benchmark::State& st) {
    // As several peers do: re-assemble and refactorise every step, then one solve.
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

} // namespace

#define SIZES Arg(2000)->Arg(20000)->Arg(200000)->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_Floor)->SIZES;
BENCHMARK(BM_FloorBanded)->SIZES;
BENCHMARK(BM_RhsProduct)->SIZES;
BENCHMARK(BM_Assembly)->SIZES;
BENCHMARK(BM_Factorisation)->SIZES;
BENCHMARK(BM_Step<Veh::Force>)->Name("BM_Step/force")->SIZES;
BENCHMARK(BM_Step<Veh::Hertz>)->Name("BM_Step/hertz")->SIZES;
BENCHMARK(BM_Step<Veh::HalfCar>)->Name("BM_Step/halfcar")->SIZES;
BENCHMARK(BM_Step<Veh::Train>)->Name("BM_Step/train3")->SIZES;
BENCHMARK(BM_NaiveStep)->Arg(2000)->Arg(20000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
