#include "fem/block_operator.hpp"

#include "fem/simd.hpp"

#include <algorithm>
#include <stdexcept>

namespace trackdyn::fem {

BlockOperator::BlockOperator(const TrackModel& model, Matrix which) : n_(model.dofs()) {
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
    // A chain: one matrix, each element's second node is the next element's first, and every
    // node's two DOFs are consecutive.
    chain_ = m4_.size() == 1 && !e4_.empty();
    for (std::size_t k = 0; chain_ && k < e4_.size(); ++k) {
        const auto& e = e4_[k];
        chain_ = e.d[1] == e.d[0] + 1 && e.d[3] == e.d[2] + 1 &&
                 (k + 1 == e4_.size() || e4_[k + 1].d[0] == e.d[2]);
    }
    if (chain_) {
        for (const auto& e : e4_) node_dof_.push_back(e.d[0]);
        node_dof_.push_back(e4_.back().d[2]);
        std::vector<char> on(static_cast<std::size_t>(n_), 0);
        for (int d : node_dof_) on[d] = on[d + 1] = 1;
        for (int d = 0; d < n_; ++d)
            if (!on[d]) off_chain_.push_back(d);
    }
}

namespace {
// Node i gathers the rows of its left element (rows 2, 3) and right element (rows 0, 1). Inside
// the chain the node's own coefficients of both elements are summed first (12 products per node
// instead of 16); the end nodes have one element each.
template <bool Add>
TRACKDYN_SIMD_INLINE void chain(const Eigen::Matrix4d& m, const int* node_dof, int nn,
                                const double* x, double* y, int i0 = 0, int i1 = -1) {
    if (i1 < 0) i1 = nn; // nodes [i0, i1)
    auto put = [&](int d, double yw, double yt) {
        if constexpr (Add) {
            y[d] += yw;
            y[d + 1] += yt;
        } else {
            y[d] = yw;
            y[d + 1] = yt;
        }
    };
    if (nn < 2) {
        if (nn == 1 && i0 == 0 && i1 == 1) put(node_dof[0], 0.0, 0.0);
        return;
    }
    if (i0 == 0 && i1 > 0) {
        const int d = node_dof[0], r = node_dof[1];
        const double a0 = x[d], a1 = x[d + 1], a2 = x[r], a3 = x[r + 1];
        put(d, m(0, 0) * a0 + m(0, 1) * a1 + m(0, 2) * a2 + m(0, 3) * a3,
            m(1, 0) * a0 + m(1, 1) * a1 + m(1, 2) * a2 + m(1, 3) * a3);
    }
    const double l00 = m(2, 0), l01 = m(2, 1), l10 = m(3, 0), l11 = m(3, 1);
    const double d00 = m(2, 2) + m(0, 0), d01 = m(2, 3) + m(0, 1), d10 = m(3, 2) + m(1, 0),
                 d11 = m(3, 3) + m(1, 1);
    const double r00 = m(0, 2), r01 = m(0, 3), r10 = m(1, 2), r11 = m(1, 3);
    const int ib = i0 > 1 ? i0 : 1, ie = i1 < nn - 1 ? i1 : nn - 1;
    for (int i = ib; i < ie; ++i) {
        const int l = node_dof[i - 1], d = node_dof[i], r = node_dof[i + 1];
        const double xl0 = x[l], xl1 = x[l + 1], x0 = x[d], x1 = x[d + 1], xr0 = x[r],
                     xr1 = x[r + 1];
        put(d, (l00 * xl0 + l01 * xl1) + (d00 * x0 + d01 * x1) + (r00 * xr0 + r01 * xr1),
            (l10 * xl0 + l11 * xl1) + (d10 * x0 + d11 * x1) + (r10 * xr0 + r11 * xr1));
    }
    if (i1 == nn) {
        const int l = node_dof[nn - 2], d = node_dof[nn - 1];
        const double a0 = x[l], a1 = x[l + 1], a2 = x[d], a3 = x[d + 1];
        put(d, m(2, 0) * a0 + m(2, 1) * a1 + m(2, 2) * a2 + m(2, 3) * a3,
            m(3, 0) * a0 + m(3, 1) * a1 + m(3, 2) * a2 + m(3, 3) * a3);
    }
}
void chain_baseline(const Eigen::Matrix4d& m, const int* nd, int nn, const double* x, double* y,
                    bool add) {
    add ? chain<true>(m, nd, nn, x, y) : chain<false>(m, nd, nn, x, y);
}
TRACKDYN_SIMD_AVX2 void chain_avx2(const Eigen::Matrix4d& m, const int* nd, int nn, const double* x,
                                   double* y, bool add) {
    add ? chain<true>(m, nd, nn, x, y) : chain<false>(m, nd, nn, x, y);
}
} // namespace

void BlockOperator::apply_chain(const double* x, double* y, bool add) const {
    const int nn = static_cast<int>(node_dof_.size());
    if (simd::current() == simd::Isa::Avx2)
        chain_avx2(m4_[0], node_dof_.data(), nn, x, y, add);
    else
        chain_baseline(m4_[0], node_dof_.data(), nn, x, y, add);
}

void BlockOperator::apply_links(const double* x, double* y) const {
    for (const auto& e : e2_) {
        const double f = e.k * (x[e.d[0]] - x[e.d[1]]);
        y[e.d[0]] += f;
        y[e.d[1]] -= f;
    }
    for (const auto& e : e1_) y[e.d] += e.k * x[e.d];
}

void BlockOperator::apply_add(const double* x, double* y) const {
    if (chain_)
        apply_chain(x, y, true);
    else
        apply_blocks(x, y);
    apply_links(x, y);
}

void BlockOperator::apply(const double* x, double* y) const {
    if (chain_) {
        apply_chain(x, y, false);
        for (int d : off_chain_) y[d] = 0;
    } else {
        std::fill(y, y + n_, 0.0);
        apply_blocks(x, y);
    }
    apply_links(x, y);
}

namespace {
using Block = SumOperator::Block;
struct SumData {
    const Eigen::Matrix4d* ma;
    const Eigen::Matrix4d* mb; // null: B has no chain
    const int* nd;
    int nn;
    const int* off;
    const void *a2, *a1, *b2, *b1; // BlockOperator::E2 / E1 arrays
    const Block* blocks;
    int nblocks;
};
template <class E2, class E1>
TRACKDYN_SIMD_INLINE void links(const E2* e2, int e2b, int e2e, const E1* e1, int e1b, int e1e,
                                const double* __restrict x, double* __restrict y) {
    for (int i = e2b; i < e2e; ++i) {
        const auto& e = e2[i];
        const double f = e.k * (x[e.d[0]] - x[e.d[1]]);
        y[e.d[0]] += f;
        y[e.d[1]] -= f;
    }
    for (int i = e1b; i < e1e; ++i) y[e1[i].d] += e1[i].k * x[e1[i].d];
}
} // namespace

#define TRACKDYN_SUM_KERNEL(SUFFIX, ATTR)                                                          \
    namespace {                                                                                    \
    ATTR void sum_##SUFFIX(const SumData& s, int k0, int k1, const double* x, const double* z,     \
                           double* y) {                                                            \
        using E2 = BlockOperator::E2;                                                              \
        using E1 = BlockOperator::E1;                                                              \
        const auto* a2 = static_cast<const E2*>(s.a2);                                             \
        const auto* a1 = static_cast<const E1*>(s.a1);                                             \
        const auto* b2 = static_cast<const E2*>(s.b2);                                             \
        const auto* b1 = static_cast<const E1*>(s.b1);                                             \
        Block p = k0 > 0 ? s.blocks[k0 - 1] : Block{0, 0, 0, 0, 0, 0};                             \
        for (int k = k0; k < k1; ++k) {                                                            \
            const Block& q = s.blocks[k];                                                          \
            chain<false>(*s.ma, s.nd, s.nn, x, y, p.node_end, q.node_end);                         \
            for (int i = p.off_end; i < q.off_end; ++i) y[s.off[i]] = 0;                           \
            links(a2, p.a2_end, q.a2_end, a1, p.a1_end, q.a1_end, x, y);                           \
            if (s.mb) chain<true>(*s.mb, s.nd, s.nn, z, y, p.node_end, q.node_end);                \
            links(b2, p.b2_end, q.b2_end, b1, p.b1_end, q.b1_end, z, y);                           \
            p = q;                                                                                 \
        }                                                                                          \
    }                                                                                              \
    }
TRACKDYN_SUM_KERNEL(baseline, )
TRACKDYN_SUM_KERNEL(avx2, TRACKDYN_SIMD_AVX2)
#undef TRACKDYN_SUM_KERNEL

SumOperator::SumOperator(const BlockOperator& a, const BlockOperator& b) : a_(a), b_(b) {
    const int nn = static_cast<int>(a.node_dof_.size());
    b_chain_ = b.chain_ && b.node_dof_ == a.node_dof_;
    fused_ = a.chain_ && nn >= 2 && a.n_ == b.n_ && (b_chain_ || b.e4_.empty()) &&
             std::is_sorted(a.node_dof_.begin(), a.node_dof_.end());
    if (!fused_) return;
    const int n = a.n_;
    // Block of each row: the rows from node i's first DOF up to the next node's belong to node i;
    // a cut before node i is allowed when no link joins a row before it to a row after it.
    std::vector<int> node_of_row(static_cast<std::size_t>(n), 0);
    for (int i = 0, d = 0; d < n; ++d) {
        while (i + 1 < nn && a.node_dof_[i + 1] <= d) ++i;
        node_of_row[d] = i;
    }
    std::vector<char> cut(static_cast<std::size_t>(nn) + 1, 1);
    for (const BlockOperator* op : {&a, &b})
        for (const auto& e : op->e2_) {
            int lo = node_of_row[e.d[0]], hi = node_of_row[e.d[1]];
            if (lo > hi) std::swap(lo, hi);
            for (int i = lo + 1; i <= hi; ++i) cut[i] = 0;
        }
    const int target = 64;
    std::vector<int> ends; // node ends of the blocks
    for (int i = target; i < nn; ++i)
        if (cut[i] && i - (ends.empty() ? 0 : ends.back()) >= target) ends.push_back(i);
    ends.push_back(nn);
    auto block_of_node = [&](int node) {
        return static_cast<int>(std::upper_bound(ends.begin(), ends.end(), node) - ends.begin());
    };
    // Each list must visit the blocks in order (the assembly runs sleeper by sleeper).
    const int nb = static_cast<int>(ends.size());
    std::vector<Block> bl(static_cast<std::size_t>(nb), Block{0, 0, 0, 0, 0, 0});
    bool ordered = true;
    auto count = [&](auto& list, auto row_of, int Block::*field) {
        int last = 0;
        for (const auto& e : list) {
            const int k = block_of_node(node_of_row[row_of(e)]);
            if (k < last) ordered = false;
            last = k;
            ++(bl[k].*field);
        }
    };
    count(
        a.e2_, [](const BlockOperator::E2& e) { return e.d[0]; }, &Block::a2_end);
    count(
        a.e1_, [](const BlockOperator::E1& e) { return e.d; }, &Block::a1_end);
    count(
        b.e2_, [](const BlockOperator::E2& e) { return e.d[0]; }, &Block::b2_end);
    count(
        b.e1_, [](const BlockOperator::E1& e) { return e.d; }, &Block::b1_end);
    count(
        a.off_chain_, [](int d) { return d; }, &Block::off_end);
    if (!ordered) { // one block: the two passes' order, in one call
        ends.assign(1, nn);
        bl.assign(1, Block{0, static_cast<int>(a.off_chain_.size()), static_cast<int>(a.e2_.size()),
                           static_cast<int>(a.e1_.size()), static_cast<int>(b.e2_.size()),
                           static_cast<int>(b.e1_.size())});
    } else {
        for (int k = 1; k < nb; ++k) { // counts to running ends
            bl[k].off_end += bl[k - 1].off_end;
            bl[k].a2_end += bl[k - 1].a2_end;
            bl[k].a1_end += bl[k - 1].a1_end;
            bl[k].b2_end += bl[k - 1].b2_end;
            bl[k].b1_end += bl[k - 1].b1_end;
        }
    }
    for (std::size_t k = 0; k < bl.size(); ++k) {
        bl[k].node_end = ends[k];
        // The chain reads the next node's two DOFs; the links stay inside the block's rows.
        ready_end_.push_back(ends[k] < nn ? std::min(n, a.node_dof_[ends[k]] + 2) : n);
    }
    blocks_ = std::move(bl);
}

void SumOperator::apply(const double* x, const double* z, double* y) const {
    apply(x, z, y, nullptr, nullptr);
}

void SumOperator::apply(const double* x, const double* z, double* y, Ready ready,
                        void* context) const {
    if (!fused_) {
        if (ready) ready(context, 0, a_.n_);
        a_.apply(x, y);
        b_.apply_add(z, y);
        return;
    }
    const SumData s{&a_.m4_[0],
                    b_chain_ ? &b_.m4_[0] : nullptr,
                    a_.node_dof_.data(),
                    static_cast<int>(a_.node_dof_.size()),
                    a_.off_chain_.data(),
                    a_.e2_.data(),
                    a_.e1_.data(),
                    b_.e2_.data(),
                    b_.e1_.data(),
                    blocks_.data(),
                    static_cast<int>(blocks_.size())};
    const bool avx2 = simd::current() == simd::Isa::Avx2;
    auto run = [&](int k0, int k1) {
        if (avx2)
            sum_avx2(s, k0, k1, x, z, y);
        else
            sum_baseline(s, k0, k1, x, z, y);
    };
    if (!ready) {
        run(0, s.nblocks);
        return;
    }
    int done = 0;
    for (int k = 0; k < s.nblocks; ++k) {
        if (ready_end_[k] > done) {
            ready(context, done, ready_end_[k]);
            done = ready_end_[k];
        }
        run(k, k + 1);
    }
    if (done < a_.n_) ready(context, done, a_.n_);
}

void BlockOperator::apply_blocks(const double* x, double* y) const {
    for (const auto& e : e4_) {
        const Eigen::Matrix4d& m = m4_[e.m];
        const double x0 = x[e.d[0]], x1 = x[e.d[1]], x2 = x[e.d[2]], x3 = x[e.d[3]];
        for (int i = 0; i < 4; ++i)
            y[e.d[i]] += m(i, 0) * x0 + m(i, 1) * x1 + m(i, 2) * x2 + m(i, 3) * x3;
    }
}

} // namespace trackdyn::fem
