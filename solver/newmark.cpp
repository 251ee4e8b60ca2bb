#include "solver/newmark.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace trackdyn::solver {

NewmarkOptions NewmarkOptions::hht(double dt, double alpha) {
    NewmarkOptions o;
    o.dt = dt;
    o.alpha = alpha;
    o.beta = (1 - alpha) * (1 - alpha) / 4;
    o.gamma = (1 - 2 * alpha) / 2;
    return o;
}

Newmark::Newmark(const CoupledModel& model, const NewmarkOptions& opt)
    : m_(&model), o_(opt), k_(opt.dt, opt.gamma, opt.beta, opt.alpha) {
    const double al = o_.alpha;
    const double a0_ = k_.c0, a1_ = k_.c1;
    const auto& sys = model.system();
    const Eigen::SparseMatrix<double> A = a0_ * sys.M + (1 + al) * (a1_ * sys.C + sys.K);
    track_.compute(A);
    if (track_.info() != Eigen::Success)
        throw std::runtime_error("Newmark: the effective track matrix could not be factorised");
    const auto& v = model.vehicle();
    const int nv = v.dofs, W = model.wheels();
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(nv, W);
    for (int w = 0; w < W; ++w)
        if (!model.is_force(w)) E(v.wheels[w].dof, w) = 1;
    if (nv > 0) {
        const Eigen::MatrixXd Av = a0_ * v.M + (1 + al) * (a1_ * v.C + v.K);
        vehicle_inv_ = Av.inverse();
        Y_ = -vehicle_inv_ * E;
    }
    rhs_.resize(model.track().dofs(), W + 1);
}

void Newmark::start(const State& s) {
    s_ = s;
    step_ = 0;
    const int n = m_->track().dofs();
    f_prev_ = Eigen::VectorXd::Zero(n);
    for (int w = 0; w < m_->wheels(); ++w) {
        const auto sh = m_->shape(w, s.t);
        for (int i = 0; i < 4; ++i) f_prev_[sh.dofs[i]] += s.F[w] * sh.n[i];
    }
    force_scale_ = std::max(1.0, s.F.cwiseAbs().maxCoeff());
}

void Newmark::step() {
    const auto& sys = m_->system();
    const auto& veh = m_->vehicle();
    const double al = o_.alpha, t1 = s_.t + o_.dt;
    const double a0_ = k_.c0, a1_ = k_.c1, a2_ = k_.c2, a3_ = k_.c3, b1_ = k_.b1, b2_ = k_.b2;
    const int W = m_->wheels(), nv = veh.dofs;

    // Track right-hand side without the contact forces at n+1.
    const Eigen::VectorXd pm = a0_ * s_.u + a2_ * s_.v + a3_ * s_.a;
    Eigen::VectorXd pc = (1 + al) * (a1_ * s_.u - b1_ * s_.v - b2_ * s_.a);
    if (al != 0) pc += al * s_.v;
    Eigen::VectorXd r = sys.M * pm + sys.C * pc - al * f_prev_;
    if (al != 0) r += al * (sys.K * s_.u);

    std::vector<CoupledModel::Shape> sh(W);
    rhs_.setZero();
    rhs_.col(0) = r;
    for (int w = 0; w < W; ++w) {
        sh[w] = m_->shape(w, t1);
        for (int i = 0; i < 4; ++i) rhs_(sh[w].dofs[i], w + 1) += sh[w].n[i];
    }
    sol_ = track_.solve(rhs_);

    // Vehicle right-hand side without the contact forces at n+1.
    Eigen::VectorXd y0;
    if (nv > 0) {
        Eigen::VectorXd rv = veh.gravity + veh.M * (a0_ * s_.y + a2_ * s_.yv + a3_ * s_.ya) +
                             (1 + al) * veh.C * (a1_ * s_.y - b1_ * s_.yv - b2_ * s_.ya);
        if (al != 0) {
            rv += al * (veh.C * s_.yv + veh.K * s_.y);
            for (int w = 0; w < W; ++w)
                if (!m_->is_force(w)) rv[veh.wheels[w].dof] += al * s_.F[w];
        }
        y0 = vehicle_inv_ * rv;
    }

    // delta = d0 + D F over the contact wheels; moving forces enter with their fixed F.
    Eigen::VectorXd F = s_.F;
    Eigen::VectorXd d0(W), rr(W);
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(W, W);
    Eigen::VectorXd x0 = sol_.col(0);
    for (int w = 0; w < W; ++w)
        if (m_->is_force(w)) x0 += (1 + al) * F[w] * sol_.col(w + 1);
    for (int w = 0; w < W; ++w) {
        rr[w] = m_->irregularity().at(m_->wheel_x(w, t1));
        if (m_->is_force(w)) continue;
        const int dof = veh.wheels[w].dof;
        d0[w] = y0[dof] - m_->rail_under(sh[w], x0) - rr[w];
        for (int k = 0; k < W; ++k) {
            if (m_->is_force(k)) continue;
            D(w, k) = (1 + al) * (Y_(dof, k) - m_->rail_under(sh[w], sol_.col(k + 1)));
        }
    }
    // Newton with backtracking on |R|: R(F) = F - h(d0 + D F).
    auto residual = [&](const Eigen::VectorXd& f, Eigen::VectorXd& R, Eigen::VectorXd& slope) {
        const Eigen::VectorXd d = d0 + D * f;
        for (int w = 0; w < W; ++w) {
            if (m_->is_force(w)) {
                R[w] = 0;
                slope[w] = 0;
                continue;
            }
            const auto h = vehicle::contact(m_->law(), d[w]);
            R[w] = f[w] - h.force;
            slope[w] = h.slope;
        }
    };
    Eigen::VectorXd R(W), slope(W);
    residual(F, R, slope);
    int it = 0;
    const double tol = o_.newton_tol * force_scale_;
    while (R.cwiseAbs().maxCoeff() > tol) {
        if (++it > o_.newton_max) {
            std::ostringstream msg;
            msg << "contact Newton iteration did not converge at t = " << t1 << " s (step "
                << step_ + 1 << "): contact force residual " << R.cwiseAbs().maxCoeff() << " N";
            throw DivergenceError(msg.str(), t1, step_ + 1);
        }
        Eigen::MatrixXd J = Eigen::MatrixXd::Identity(W, W);
        for (int w = 0; w < W; ++w)
            if (!m_->is_force(w)) J.row(w) -= slope[w] * D.row(w);
        const Eigen::VectorXd dF = J.partialPivLu().solve(-R);
        double lam = 1, r0 = R.norm();
        Eigen::VectorXd Ft, Rt(W), st(W);
        for (int ls = 0; ls < 30; ++ls, lam *= 0.5) {
            Ft = F + lam * dF;
            residual(Ft, Rt, st);
            if (Rt.norm() < (1 - 1e-4 * lam) * r0) break;
        }
        F = Ft;
        R = Rt;
        slope = st;
    }
    newton_last_ = it;
    newton_total_ += it;

    // Update the state.
    Eigen::VectorXd u1 = x0;
    for (int w = 0; w < W; ++w)
        if (!m_->is_force(w)) u1 += (1 + al) * F[w] * sol_.col(w + 1);
    const Eigen::VectorXd a1 = a0_ * (u1 - s_.u) - a2_ * s_.v - a3_ * s_.a;
    s_.v += o_.dt * ((1 - o_.gamma) * s_.a + o_.gamma * a1);
    s_.a = a1;
    s_.u = u1;
    if (nv > 0) {
        Eigen::VectorXd y1 = y0;
        for (int w = 0; w < W; ++w)
            if (!m_->is_force(w)) y1 += (1 + al) * F[w] * Y_.col(w);
        const Eigen::VectorXd ya1 = a0_ * (y1 - s_.y) - a2_ * s_.yv - a3_ * s_.ya;
        s_.yv += o_.dt * ((1 - o_.gamma) * s_.ya + o_.gamma * ya1);
        s_.ya = ya1;
        s_.y = y1;
    }
    const Eigen::VectorXd d = d0 + D * F;
    for (int w = 0; w < W; ++w) s_.delta[w] = m_->is_force(w) ? 0.0 : d[w];
    s_.F = F;
    s_.t = t1;
    ++step_;
    f_prev_.setZero();
    for (int w = 0; w < W; ++w)
        for (int i = 0; i < 4; ++i) f_prev_[sh[w].dofs[i]] += F[w] * sh[w].n[i];

    check_state(s_, step_, "Newmark");
}

} // namespace trackdyn::solver
