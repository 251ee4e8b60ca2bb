// The matrix-free operator must be the assembled matrix: same products as the sparse M and C.
#include "fem/block_operator.hpp"
#include "fem/simd.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace trackdyn;

TEST_CASE("block operator equals the assembled sparse matrices", "[fem][block]") {
    const bool timoshenko = GENERATE(false, true);
    fem::TrackSpec t;
    t.sleepers = 31;
    t.elements_per_bay = 3;
    t.rail.timoshenko = timoshenko;
    t.rail.rayleigh_mass = 2.0;
    t.rail.rayleigh_stiff = 1e-5;
    fem::SupportStack s;
    s.ballast_m = 400;
    s.subgrade_k = 90e6;
    s.subgrade_c = 20e3;
    s.shear_k = 3e7;
    s.shear_c = 1e3;
    t.supports.assign(t.sleepers, s);
    t.supports[7].pad_c = 1.5e5; // one different sleeper
    const fem::TrackModel m(t);
    const auto sys = fem::assemble_sparse(m);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(m.dofs(), -3, 5).array().cos();
    for (auto [which, A] : {std::pair{fem::Matrix::M, &sys.M}, std::pair{fem::Matrix::C, &sys.C},
                            std::pair{fem::Matrix::K, &sys.K}}) {
        const fem::BlockOperator op(m, which);
        Eigen::VectorXd y = Eigen::VectorXd::Zero(m.dofs());
        op.apply_add(x.data(), y.data());
        const Eigen::VectorXd ref = *A * x;
        // The same terms summed in another order: round-off only.
        CHECK((y - ref).norm() <= 1e-12 * ref.norm());
        // apply() overwrites whatever y held (NaN here, so that a DOF left unwritten shows).
        Eigen::VectorXd z = Eigen::VectorXd::Constant(m.dofs(), std::nan(""));
        op.apply(x.data(), z.data());
        CHECK((z - ref).norm() <= 1e-12 * ref.norm());
    }
}

TEST_CASE("the fused M and C product equals the two passes to the last bit", "[fem][block]") {
    // 0: shear-coupled ballast masses and a Rayleigh-damped rail (links across every bay: one
    // block; C has the rail's chain); 1: a plain ballasted track (several blocks); 2: the same
    // with equal bays (the rail-seat kernel); 3: equal bays with ballast masses and an
    // under-sleeper pad (more links per bay than the rail seat's: the blocked kernel).
    const int kind = GENERATE(0, 1, 2, 3);
    fem::TrackSpec t;
    t.sleepers = kind == 0 ? 31 : 150;
    t.elements_per_bay = kind == 0 ? 3 : kind == 3 ? 4 : 5;
    fem::SupportStack s;
    s.subgrade_k = 90e6;
    s.subgrade_c = 20e3;
    if (kind == 0) {
        t.rail.rayleigh_mass = 2.0;
        t.rail.rayleigh_stiff = 1e-5;
        s.ballast_m = 400;
        s.shear_k = 3e7;
        s.shear_c = 1e3;
    }
    if (kind == 3) {
        s.ballast_m = 400;
        s.usp_k = 80e6;
        s.usp_c = 5e3;
    }
    t.supports.assign(t.sleepers, s);
    if (kind < 2) t.supports[7].pad_c = 1.5e5;
    const fem::TrackModel m(t);
    const int n = m.dofs();
    const fem::BlockOperator M(m, fem::Matrix::M), C(m, fem::Matrix::C);
    const fem::SumOperator MC(M, C);
    REQUIRE(MC.fused());
    CHECK((kind == 0 ? MC.block_count() == 1 : MC.block_count() > 1));
    CHECK(MC.uniform() == (kind == 2));
    if (MC.uniform()) CHECK(MC.period() == t.elements_per_bay);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -3, 5).array().cos();
    const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(n, -2, 7).array().sin();
    Eigen::VectorXd ref(n);
    M.apply(x.data(), ref.data());
    C.apply_add(z.data(), ref.data());

    Eigen::VectorXd y = Eigen::VectorXd::Constant(n, std::nan("")); // a row left unwritten shows
    MC.apply(x.data(), z.data(), y.data());
    CHECK(y == ref);

    // With the inputs produced block by block: x and z hold NaN until offered; the rows are
    // offered in order, each once, and y is written only behind them.
    struct Feed {
        const Eigen::VectorXd *x, *z;
        Eigen::VectorXd xs, zs, y;
        int next = 0;
        bool in_order = true, y_behind = true;
    } f{&x, &z, Eigen::VectorXd::Constant(n, std::nan("")),
        Eigen::VectorXd::Constant(n, std::nan("")), Eigen::VectorXd::Constant(n, std::nan(""))};
    auto ready = [](void* c, int r0, int r1) {
        auto& q = *static_cast<Feed*>(c);
        q.in_order = q.in_order && r0 == q.next && r1 > r0;
        q.next = r1;
        for (int i = r0; i < q.y.size(); ++i) q.y_behind = q.y_behind && std::isnan(q.y[i]);
        q.xs.segment(r0, r1 - r0) = q.x->segment(r0, r1 - r0);
        q.zs.segment(r0, r1 - r0) = q.z->segment(r0, r1 - r0);
    };
    MC.apply(f.xs.data(), f.zs.data(), f.y.data(), ready, &f);
    CHECK(f.in_order);
    CHECK(f.next == n);
    CHECK(f.y_behind);
    CHECK(f.y == ref);
}

TEST_CASE("the rail-seat kernel gives the same bits with AVX2 and with the baseline instructions",
          "[fem][block]") {
    if (!fem::simd::supported(fem::simd::Isa::Avx2)) return; // nothing to compare on this CPU
    fem::TrackSpec t;
    t.sleepers = 90;
    t.elements_per_bay = 4;
    fem::SupportStack s;
    s.subgrade_k = 90e6;
    s.subgrade_c = 20e3;
    t.supports.assign(t.sleepers, s);
    const fem::TrackModel m(t);
    const int n = m.dofs();
    const fem::BlockOperator M(m, fem::Matrix::M), C(m, fem::Matrix::C);
    const fem::SumOperator MC(M, C);
    REQUIRE(MC.uniform());
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -3, 5).array().cos();
    const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(n, -2, 7).array().sin();
    auto product = [&](fem::simd::Isa isa) {
        const fem::simd::Isa saved = fem::simd::current();
        fem::simd::force(isa);
        Eigen::VectorXd y = Eigen::VectorXd::Constant(n, std::nan(""));
        MC.apply(x.data(), z.data(), y.data());
        fem::simd::force(saved);
        return y;
    };
    const Eigen::VectorXd avx2 = product(fem::simd::Isa::Avx2);
    CHECK(avx2 == product(fem::simd::Isa::Baseline));
    // And both equal the assembled matrices' product up to the order of the sums.
    const auto sys = fem::assemble_sparse(m);
    const Eigen::VectorXd ref = sys.M * x + sys.C * z;
    CHECK((avx2 - ref).norm() <= 1e-12 * ref.norm()); // round-off of a few terms per row
}
