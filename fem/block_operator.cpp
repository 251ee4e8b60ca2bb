#include "fem/block_operator.hpp"

#include <stdexcept>

namespace trackdyn::fem {

BlockOperator::BlockOperator(const TrackModel& model, Matrix which) {
    model.assemble(
        [&](Matrix w, std::span<const int> dofs, const Eigen::Ref<const Eigen::MatrixXd>& b) {
            if (w != which) return;
            if (dofs.size() == 4) {
                int idx = -1;
                for (std::size_t i = 0; i < m4_.size(); ++i)
                    if (m4_[i] == b) idx = static_cast<int>(i);
                if (idx < 0) {
                    m4_.push_back(b);
                    idx = static_cast<int>(m4_.size()) - 1;
                }
                e4_.push_back({{dofs[0], dofs[1], dofs[2], dofs[3]}, idx});
            } else if (dofs.size() == 2) {
                if (!(b(0, 0) == b(1, 1) && b(0, 1) == -b(0, 0) && b(1, 0) == -b(0, 0)))
                    throw std::logic_error("BlockOperator: a 2x2 block that is not a Kelvin link");
                e2_.push_back({{dofs[0], dofs[1]}, b(0, 0)});
            } else if (dofs.size() == 1) {
                e1_.push_back({dofs[0], b(0, 0)});
            } else {
                throw std::logic_error("BlockOperator: unexpected block size");
            }
        });
}

void BlockOperator::apply_add(const double* x, double* y) const {
    for (const auto& e : e4_) {
        const Eigen::Matrix4d& m = m4_[e.m];
        const double x0 = x[e.d[0]], x1 = x[e.d[1]], x2 = x[e.d[2]], x3 = x[e.d[3]];
        for (int i = 0; i < 4; ++i)
            y[e.d[i]] += m(i, 0) * x0 + m(i, 1) * x1 + m(i, 2) * x2 + m(i, 3) * x3;
    }
    for (const auto& e : e2_) {
        const double f = e.k * (x[e.d[0]] - x[e.d[1]]);
        y[e.d[0]] += f;
        y[e.d[1]] -= f;
    }
    for (const auto& e : e1_) y[e.d] += e.k * x[e.d];
}

} // namespace trackdyn::fem
