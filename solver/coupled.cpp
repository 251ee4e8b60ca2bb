#include "solver/coupled.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trackdyn::solver {

CoupledModel::CoupledModel(const fem::TrackModel& track, vehicle::Vehicle veh,
                           vehicle::ContactLaw law, geometry::Irregularity irr, double speed,
                           double x_start)
    : track_(&track), sys_(fem::assemble_sparse(track)), veh_(std::move(veh)), law_(law),
      irr_(std::move(irr)), speed_(speed), x_start_(x_start) {}

CoupledModel::Shape CoupledModel::shape(int w, double t, double origin) const {
    const double x = wheel_x(w, t) - origin;
    const auto p = track_->locate(x);
    return {track_->element_dofs(p.element), track_->shape(p), track_->local_bending_w(p, x, 1.0)};
}

CoupledModel::Contact CoupledModel::contact(const Shape& s, double d_free) const {
    const auto h0 = vehicle::contact(law_, d_free);
    if (s.local <= 0 || h0.slope == 0) return {h0.force, h0.slope, d_free};
    const double c = s.local;
    if (law_.kind == vehicle::ContactLaw::Kind::Linear) {
        const double F = h0.force / (1 + c * h0.slope);
        return {F, h0.slope / (1 + c * h0.slope), d_free - c * F};
    }
    // Hertz: the penetration delta solves phi(delta) = delta + c h(delta) - d_free = 0, convex and
    // rising for delta > 0, with phi(d_free) = c h(d_free) >= 0: Newton from d_free descends
    // monotonically onto the root. c h' is a few thousandths on a standard rail, so two or three
    // iterations reach the round-off floor.
    double delta = d_free;
    for (int it = 0; it < 50; ++it) {
        const auto h = vehicle::contact(law_, delta);
        const double step = (delta + c * h.force - d_free) / (1 + c * h.slope);
        delta -= step;
        if (!(std::abs(step) > 1e-15 * d_free)) break;
    }
    const auto h = vehicle::contact(law_, delta);
    return {h.force, h.slope / (1 + c * h.slope), delta};
}

State static_equilibrium(const CoupledModel& m, double t, double origin,
                         const Eigen::VectorXd* track_load) {
    return static_equilibrium(m, StiffnessFactor(m.system().K), t, origin, track_load);
}

State static_equilibrium(const CoupledModel& m, const StiffnessFactor& ldlt, double t,
                         double origin, const Eigen::VectorXd* track_load) {
    const int n = m.track().dofs(), nv = m.vehicle().dofs, W = m.wheels();
    const auto& veh = m.vehicle();
    if (ldlt.info() != Eigen::Success)
        throw std::runtime_error("static equilibrium: the track stiffness matrix is singular");

    // Track flexibility at the wheels: s_w = K^-1 N_w, G_wk = N_w^T s_k.
    std::vector<CoupledModel::Shape> sh;
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, W);
    for (int w = 0; w < W; ++w) {
        sh.push_back(m.shape(w, t, origin));
        for (int i = 0; i < 4; ++i) N(sh[w].dofs[i], w) += sh[w].n[i];
    }
    const Eigen::MatrixXd S = ldlt.solve(N);
    Eigen::MatrixXd G = N.transpose() * S;
    for (int w = 0; w < W; ++w) G(w, w) += sh[w].local; // the loaded element's own bending
    Eigen::VectorXd r(W);
    for (int w = 0; w < W; ++w) r[w] = m.irregularity().at(m.wheel_x(w, t));
    // A fixed track load deflects the rail under each wheel by N_w^T K^-1 f: a shift of the
    // contact's reference, like the irregularity.
    Eigen::VectorXd ue = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd rc = r;
    if (track_load) {
        ue = ldlt.solve(*track_load);
        rc += N.transpose() * ue;
    }

    // Unknowns: vehicle DOFs y (nv) and contact forces of the DOF wheels.
    // R1 = Kv y + E F - g = 0;  R2_w = F_w - h(y_dof(w) - sum_k G_wk F_k - r_w) = 0.
    Eigen::VectorXd F = vehicle::static_wheel_loads(veh);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(nv);
    {
        // Initial guess: the vehicle's bodies settle on the wheels' static penetration.
        Eigen::VectorXd base = G * F + rc;
        double mean = 0;
        int cnt = 0;
        for (int w = 0; w < W; ++w)
            if (!m.is_force(w)) {
                y[veh.wheels[w].dof] = base[w] + vehicle::contact_penetration(m.law(), F[w]);
                mean += y[veh.wheels[w].dof];
                ++cnt;
            }
        if (cnt) {
            mean /= cnt;
            for (int i = 0; i < nv; ++i) {
                bool wheel = false;
                for (const auto& wh : veh.wheels) wheel = wheel || wh.dof == i;
                if (!wheel) y[i] = veh.dof_names[i].find("pitch") != std::string::npos ? 0.0 : mean;
            }
            // Sprung bodies: solve the free DOFs with the wheels fixed at their guess.
            std::vector<int> fr;
            for (int i = 0; i < nv; ++i) {
                bool wheel = false;
                for (const auto& wh : veh.wheels) wheel = wheel || wh.dof == i;
                if (!wheel) fr.push_back(i);
            }
            if (!fr.empty()) {
                const int nf = static_cast<int>(fr.size());
                Eigen::MatrixXd Kff(nf, nf);
                Eigen::VectorXd rhs(nf);
                for (int i = 0; i < nf; ++i) {
                    rhs[i] = veh.gravity[fr[i]];
                    for (int j = 0; j < nv; ++j) {
                        bool isf = false;
                        for (int k = 0; k < nf; ++k) isf = isf || fr[k] == j;
                        if (!isf) rhs[i] -= veh.K(fr[i], j) * y[j];
                    }
                    for (int j = 0; j < nf; ++j) Kff(i, j) = veh.K(fr[i], fr[j]);
                }
                const Eigen::VectorXd yf = Kff.fullPivLu().solve(rhs);
                for (int i = 0; i < nf; ++i) y[fr[i]] = yf[i];
            }
        }
    }
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(nv, W);
    for (int w = 0; w < W; ++w)
        if (!m.is_force(w)) E(veh.wheels[w].dof, w) = 1;

    const double scale = std::max(1.0, F.cwiseAbs().maxCoeff());
    bool converged = nv == 0;
    for (int it = 0; it < 100 && !converged; ++it) {
        Eigen::VectorXd R(nv + W);
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nv + W, nv + W);
        R.head(nv) = veh.K * y + E * F - veh.gravity;
        J.topLeftCorner(nv, nv) = veh.K;
        J.topRightCorner(nv, W) = E;
        const Eigen::VectorXd GF = G * F;
        for (int w = 0; w < W; ++w) {
            J(nv + w, nv + w) = 1;
            if (m.is_force(w)) {
                R[nv + w] = 0;
                continue;
            }
            const double d = y[veh.wheels[w].dof] - GF[w] - rc[w];
            const auto h = vehicle::contact(m.law(), d);
            R[nv + w] = F[w] - h.force;
            J(nv + w, veh.wheels[w].dof) -= h.slope;
            for (int k = 0; k < W; ++k)
                if (!m.is_force(k)) J(nv + w, nv + k) += h.slope * G(w, k);
        }
        const Eigen::VectorXd dx = J.fullPivLu().solve(-R);
        y += dx.head(nv);
        F += dx.tail(W);
        converged = R.tail(W).cwiseAbs().maxCoeff() < 1e-9 * scale &&
                    dx.tail(W).cwiseAbs().maxCoeff() < 1e-9 * scale;
    }
    if (!converged)
        throw std::runtime_error(
            "static equilibrium of vehicle and track did not converge at t = " + std::to_string(t) +
            " s");
    State s;
    s.t = t;
    s.u = S * F + ue; // nodal values; the local bending under each wheel is in delta
    s.v = s.a = Eigen::VectorXd::Zero(n);
    s.y = y;
    s.yv = s.ya = Eigen::VectorXd::Zero(nv);
    s.F = F;
    s.delta = Eigen::VectorXd::Zero(W);
    for (int w = 0; w < W; ++w)
        if (!m.is_force(w))
            s.delta[w] =
                y[veh.wheels[w].dof] - m.rail_under(sh[w], s.u) - sh[w].local * F[w] - r[w];
    return s;
}

State moving_start(const CoupledModel& m, double t, double origin) {
    return moving_start(m, StiffnessFactor(m.system().K), t, origin);
}

namespace {

// The vehicle's part of the moving start (see moving_start): each wheel moves with the profile
// under it, the other DOFs follow the wheels quasi-statically, and the acceleration is the one the
// forces give.
void follow_contact(const CoupledModel& m, double t, State& s) {
    const auto& veh = m.vehicle();
    const int nv = veh.dofs, W = m.wheels();
    if (nv == 0) return;
    const double V = m.speed();
    // A wheel's vertical velocity is V r'(x_w): the slope of the irregularity it runs onto. The
    // track's static deflection travels with the wheel (quasi-statically, as the static state
    // assumes), so the slope of the frozen deflection bowl at the contact point is not part of it:
    // counted in, it gives the wheel a velocity the rail's field does not carry and a start
    // transient on the smooth track (on cases/paper_dynamic.ini, not settled within 4 m instead of
    // 2.32 m). r' is a forward difference over 1 um (a defect's or a profile's slope may jump at
    // x_w): the truncation error (1 um / 2) r'' is 1e-8 of the slope on the shortest waves of
    // interest (0.05 m), the round-off 1e-16 r / 1 um is far below it.
    std::vector<bool> is_wheel(static_cast<std::size_t>(nv), false);
    Eigen::VectorXd yv = Eigen::VectorXd::Zero(nv);
    for (int w = 0; w < W; ++w) {
        if (m.is_force(w)) continue;
        const int dof = veh.wheels[w].dof;
        is_wheel[static_cast<std::size_t>(dof)] = true;
        const double xw = m.wheel_x(w, t), hx = 1e-6;
        const auto& irr = m.irregularity();
        yv[dof] = V * (irr.at(xw + hx) - irr.at(xw)) / hx;
    }
    // The other DOFs (bogie and car body bounce and pitch) follow the wheels as the static
    // equilibrium does: K_ff yv_f = -K_fw yv_w, so that no suspension spring changes its force.
    std::vector<int> fr;
    for (int i = 0; i < nv; ++i)
        if (!is_wheel[static_cast<std::size_t>(i)]) fr.push_back(i);
    if (!fr.empty()) {
        const int nf = static_cast<int>(fr.size());
        Eigen::MatrixXd Kff(nf, nf);
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
        for (int i = 0; i < nf; ++i) {
            for (int j = 0; j < nf; ++j) Kff(i, j) = veh.K(fr[i], fr[j]);
            for (int j = 0; j < nv; ++j)
                if (is_wheel[static_cast<std::size_t>(j)]) rhs[i] -= veh.K(fr[i], j) * yv[j];
        }
        Eigen::FullPivLU<Eigen::MatrixXd> lu(Kff);
        if (lu.isInvertible()) {
            const Eigen::VectorXd vf = lu.solve(rhs);
            for (int i = 0; i < nf; ++i) yv[fr[i]] = vf[i];
        }
    }
    // The consistent acceleration: Mv ya = g - E F - Cv yv - Kv y.
    Eigen::VectorXd load = veh.gravity - veh.C * yv - veh.K * s.y;
    for (int w = 0; w < W; ++w)
        if (!m.is_force(w)) load[veh.wheels[w].dof] -= s.F[w];
    Eigen::FullPivLU<Eigen::MatrixXd> mass(veh.M);
    if (!mass.isInvertible()) return;
    const Eigen::VectorXd ya = mass.solve(load);
    if (!yv.allFinite() || !ya.allFinite()) return;
    s.yv = yv;
    s.ya = ya;
}

// The track's part of the moving start.
void track_start(const CoupledModel& m, const StiffnessFactor& stiff, double t, double origin,
                 State& s) {
    const auto& tr = m.track();
    using Ldlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower,
                                       Eigen::NaturalOrdering<int>>;
    const auto& sys = m.system();
    const int n = tr.dofs();
    // Massless DOFs (the internal nodes of viscoelastic layers) carry no inertia: the
    // acceleration is solved on the DOFs with mass, and each massless DOF's velocity follows its
    // own first-order row, C v + K u = 0 there (a massless row of a dashpot and springs).
    std::vector<int> massive, of(static_cast<std::size_t>(n), -1);
    const Eigen::VectorXd md = sys.M.diagonal();
    for (int i = 0; i < n; ++i)
        if (md[i] != 0) {
            of[i] = static_cast<int>(massive.size());
            massive.push_back(i);
        }
    const int nm = static_cast<int>(massive.size());
    Eigen::SparseMatrix<double> Mm(nm, nm);
    {
        std::vector<Eigen::Triplet<double>> tr_m;
        for (int k = 0; k < sys.M.outerSize(); ++k)
            for (Eigen::SparseMatrix<double>::InnerIterator it(sys.M, k); it; ++it) {
                if (of[it.row()] < 0 || of[it.col()] < 0) {
                    if (it.value() != 0) return; // a row with mass off its diagonal only
                    continue;
                }
                tr_m.emplace_back(of[it.row()], of[it.col()], it.value());
            }
        Mm.setFromTriplets(tr_m.begin(), tr_m.end());
    }
    const Ldlt mass(Mm);
    if (mass.info() != Eigen::Success || (mass.vectorD().array() <= 0).any()) return;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n), fx = Eigen::VectorXd::Zero(n);
    for (int w = 0; w < m.wheels(); ++w) {
        const auto p = tr.locate(m.wheel_x(w, t) - origin);
        const auto d = tr.element_dofs(p.element);
        const auto nx = fem::shape_w_dx(p.xi, tr.element_length(), tr.shear_phi());
        const auto nw = tr.shape(p);
        for (int i = 0; i < 4; ++i) {
            f[d[i]] += s.F[w] * nw[i];
            fx[d[i]] += s.F[w] * nx[i];
        }
    }
    s.v = m.speed() * stiff.solve(fx);
    if (nm < n) {
        // The massless rows together, C_qq v_q = -(K u)_q - C_qm v_m: internal nodes next to
        // each other (an under-sleeper pad's, a ballast mat's) are solved at once.
        std::vector<int> mless, at(static_cast<std::size_t>(n), -1);
        for (int q = 0; q < n; ++q)
            if (of[q] < 0) {
                at[q] = static_cast<int>(mless.size());
                mless.push_back(q);
            }
        const int nq = static_cast<int>(mless.size());
        const Eigen::VectorXd ku = sys.K * s.u;
        Eigen::VectorXd rhs(nq);
        std::vector<Eigen::Triplet<double>> cq;
        for (int i = 0; i < nq; ++i) {
            const int q = mless[i];
            rhs[i] = -ku[q];
            for (Eigen::SparseMatrix<double>::InnerIterator it(sys.C, q); it; ++it) {
                if (at[it.row()] >= 0)
                    cq.emplace_back(at[it.row()], i, it.value());
                else
                    rhs[i] -= it.value() * s.v[it.row()]; // C is symmetric: column q is row q
            }
        }
        Eigen::SparseMatrix<double> Cq(nq, nq);
        Cq.setFromTriplets(cq.begin(), cq.end());
        const Ldlt damp(Cq);
        // An undamped massless DOF has no velocity of its own: start from rest.
        if (damp.info() != Eigen::Success || (damp.vectorD().array() <= 0).any()) return;
        const Eigen::VectorXd vq = damp.solve(rhs);
        for (int i = 0; i < nq; ++i) s.v[mless[i]] = vq[i];
    }
    Eigen::VectorXd r = f - sys.C * s.v - sys.K * s.u;
    if (m.pads()) add_pad_load(m, pad_zone(m, t, origin), s.u, r);
    Eigen::VectorXd rm(nm);
    for (int i = 0; i < nm; ++i) rm[i] = r[massive[i]];
    const Eigen::VectorXd am = mass.solve(rm);
    s.a = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < nm; ++i) s.a[massive[i]] = am[i];
    if (!s.v.allFinite() || !s.a.allFinite()) s.v = s.a = Eigen::VectorXd::Zero(n);
}

} // namespace

State moving_start(const CoupledModel& m, const StiffnessFactor& stiff, double t, double origin) {
    State s =
        m.pads() ? static_equilibrium_pads(m, t, origin) : static_equilibrium(m, stiff, t, origin);
    track_start(m, stiff, t, origin, s);
    follow_contact(m, t, s);
    return s;
}

} // namespace trackdyn::solver
