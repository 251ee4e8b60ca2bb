#include "solver/integrator.hpp"

#include <cmath>
#include <sstream>

namespace trackdyn::solver {

namespace {
// Index of the first non-finite entry, or -1.
Eigen::Index first_bad(const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return i;
    return -1;
}
} // namespace

std::string state_problem(const State& s, double max_rail_displacement) {
    struct Item {
        const Eigen::VectorXd* v;
        const char* name;
        const char* index;
    };
    const Item items[] = {{&s.F, "contact force", "wheel"},      {&s.u, "rail displacement", "DOF"},
                          {&s.v, "rail velocity", "DOF"},        {&s.a, "rail acceleration", "DOF"},
                          {&s.y, "vehicle displacement", "DOF"}, {&s.yv, "vehicle velocity", "DOF"},
                          {&s.ya, "vehicle acceleration", "DOF"}};
    std::ostringstream msg;
    for (const auto& it : items) {
        const Eigen::Index i = first_bad(*it.v);
        if (i < 0) continue;
        msg << "non-finite " << it.name << " (" << it.index << " " << i << ": " << (*it.v)[i]
            << ")";
        return msg.str();
    }
    if (s.u.size() > 0) {
        Eigen::Index i = 0;
        const double umax = s.u.cwiseAbs().maxCoeff(&i);
        if (umax > max_rail_displacement) {
            msg << "rail displacement " << umax << " m (DOF " << i << ") exceeds "
                << max_rail_displacement << " m";
            return msg.str();
        }
    }
    return {};
}

void check_state(const State& s, long step, const std::string& integrator) {
    const std::string p = state_problem(s);
    if (p.empty()) return;
    std::ostringstream msg;
    msg << integrator << ": the integration diverged at t = " << s.t << " s (step " << step
        << "): " << p;
    throw DivergenceError(msg.str(), s.t, step);
}

} // namespace trackdyn::solver
