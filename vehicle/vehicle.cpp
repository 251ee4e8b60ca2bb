#include "vehicle/vehicle.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace trackdyn::vehicle {

double Vehicle::length() const {
    double lo = 0;
    for (const auto& w : wheels) lo = std::min(lo, w.offset);
    return lo < 0 ? -lo : 0.0; // not -0 for a single wheel (it shows in messages)
}

int VehicleBuilder::body(const Body& b) {
    if (!(b.mass > 0))
        throw std::invalid_argument("vehicle body '" + b.name + "': mass must be > 0");
    B x{b, ndof_++, -1};
    if (b.inertia > 0) x.phi = ndof_++;
    bodies_.push_back(x);
    return static_cast<int>(bodies_.size()) - 1;
}

void VehicleBuilder::dead_load(int b, double load) {
    bodies_.at(b).load += load;
}

void VehicleBuilder::suspension(int upper, double d_upper, int lower, double d_lower, double k,
                                double c) {
    springs_.push_back({upper, d_upper, lower, d_lower, k, c});
}

void VehicleBuilder::wheel(int b, double offset, const std::string& name) {
    wheels_.push_back({bodies_.at(b).z, offset, 0, name});
}

void VehicleBuilder::moving_force(double force, double offset, const std::string& name) {
    wheels_.push_back({-1, offset, force, name});
}

Vehicle VehicleBuilder::build() const {
    Vehicle v;
    v.dofs = ndof_;
    v.M = Eigen::MatrixXd::Zero(ndof_, ndof_);
    v.C = v.K = v.M;
    v.gravity = Eigen::VectorXd::Zero(ndof_);
    v.dof_names.resize(ndof_);
    for (const auto& b : bodies_) {
        v.M(b.z, b.z) = b.body.mass;
        v.gravity[b.z] = b.body.mass * g0 + b.load;
        v.dof_names[b.z] = b.body.name + ".z";
        if (b.phi >= 0) {
            v.M(b.phi, b.phi) = b.body.inertia;
            v.dof_names[b.phi] = b.body.name + ".pitch";
        }
    }
    // A suspension stretches by (z_l + d_l phi_l) - (z_u + d_u phi_u): K += k a a^T.
    for (const auto& s : springs_) {
        Eigen::VectorXd a = Eigen::VectorXd::Zero(ndof_);
        const auto& u = bodies_.at(s.u);
        const auto& l = bodies_.at(s.l);
        a[u.z] -= 1;
        if (u.phi >= 0) a[u.phi] -= s.du;
        a[l.z] += 1;
        if (l.phi >= 0) a[l.phi] += s.dl;
        v.K += s.k * a * a.transpose();
        v.C += s.c * a * a.transpose();
    }
    v.wheels = wheels_;
    std::stable_sort(v.wheels.begin(), v.wheels.end(),
                     [](const Wheel& a, const Wheel& b) { return a.offset > b.offset; });
    return v;
}

Vehicle moving_force(double P) {
    VehicleBuilder b;
    b.moving_force(P, 0, "force");
    return b.build();
}

Vehicle unsprung_mass(double m_u, double P_s) {
    VehicleBuilder b;
    const int w = b.body({"wheel", m_u, 0});
    b.dead_load(w, P_s);
    b.wheel(w, 0, "wheel");
    return b.build();
}

Vehicle quarter_car(double m_u, double m_s, double k1, double c1) {
    VehicleBuilder b;
    const int s = b.body({"body", m_s, 0});
    const int w = b.body({"wheel", m_u, 0});
    b.suspension(s, 0, w, 0, k1, c1);
    b.wheel(w, 0, "wheel");
    return b.build();
}

Vehicle half_car(const HalfCar& p) {
    VehicleBuilder b;
    const double lc = p.bogie_distance / 2, lt = p.wheelbase / 2;
    // The vehicle's reference is its centre; wheels are re-based on the front wheel below.
    const int body = b.body({"body", p.m_body, p.I_body});
    const int front = b.body({"bogie1", p.m_bogie, p.I_bogie});
    const int rear = b.body({"bogie2", p.m_bogie, p.I_bogie});
    b.suspension(body, lc, front, 0, p.k2, p.c2);
    b.suspension(body, -lc, rear, 0, p.k2, p.c2);
    const int bogies[2] = {front, rear};
    const double centres[2] = {lc, -lc};
    int n = 1;
    for (int i = 0; i < 2; ++i) {
        for (double d : {lt, -lt}) {
            const int w = b.body({"wheel" + std::to_string(n), p.m_wheel, 0});
            b.suspension(bogies[i], d, w, 0, p.k1, p.c1);
            b.wheel(w, centres[i] + d - (lc + lt), "wheel" + std::to_string(n));
            ++n;
        }
    }
    return b.build();
}

Vehicle train(const std::vector<Vehicle>& cars, const std::vector<double>& gaps) {
    if (cars.empty()) throw std::invalid_argument("a train needs at least one vehicle");
    if (gaps.size() + 1 != cars.size())
        throw std::invalid_argument("a train of N vehicles needs N - 1 gaps");
    Vehicle t;
    for (const auto& c : cars) t.dofs += c.dofs;
    t.M = Eigen::MatrixXd::Zero(t.dofs, t.dofs);
    t.C = t.K = t.M;
    t.gravity = Eigen::VectorXd::Zero(t.dofs);
    int base = 0;
    double front = 0;
    for (std::size_t i = 0; i < cars.size(); ++i) {
        const auto& c = cars[i];
        t.M.block(base, base, c.dofs, c.dofs) = c.M;
        t.C.block(base, base, c.dofs, c.dofs) = c.C;
        t.K.block(base, base, c.dofs, c.dofs) = c.K;
        t.gravity.segment(base, c.dofs) = c.gravity;
        for (const auto& n : c.dof_names)
            t.dof_names.push_back("car" + std::to_string(i + 1) + "." + n);
        for (auto w : c.wheels) {
            if (w.dof >= 0) w.dof += base;
            w.offset += front;
            w.name = "car" + std::to_string(i + 1) + "." + w.name;
            t.wheels.push_back(w);
        }
        if (i + 1 < cars.size()) front -= c.length() + gaps[i];
        base += c.dofs;
    }
    return t;
}

Eigen::VectorXd static_wheel_loads(const Vehicle& v) {
    const int W = static_cast<int>(v.wheels.size());
    Eigen::VectorXd F(W);
    std::vector<int> fixed(v.dofs, 0);
    for (int w = 0; w < W; ++w)
        if (v.wheels[w].dof >= 0) fixed[v.wheels[w].dof] = 1;
    std::vector<int> free;
    for (int i = 0; i < v.dofs; ++i)
        if (!fixed[i]) free.push_back(i);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(v.dofs);
    if (!free.empty()) {
        const int nf = static_cast<int>(free.size());
        Eigen::MatrixXd Kff(nf, nf);
        Eigen::VectorXd gf(nf);
        for (int i = 0; i < nf; ++i) {
            gf[i] = v.gravity[free[i]];
            for (int j = 0; j < nf; ++j) Kff(i, j) = v.K(free[i], free[j]);
        }
        Eigen::FullPivLU<Eigen::MatrixXd> lu(Kff);
        if (lu.rank() < nf)
            throw std::runtime_error("the vehicle is a mechanism on rigid supports (check its "
                                     "suspensions and masses)");
        const Eigen::VectorXd yf = lu.solve(gf);
        for (int i = 0; i < nf; ++i) y[free[i]] = yf[i];
    }
    // Reaction at a wheel DOF: gravity on it minus the suspension force K y.
    const Eigen::VectorXd r = v.gravity - v.K * y;
    for (int w = 0; w < W; ++w)
        F[w] = v.wheels[w].dof >= 0 ? r[v.wheels[w].dof] : v.wheels[w].force;
    return F;
}

} // namespace trackdyn::vehicle
