#include "fem/block_operator.hpp"

#include "fem/simd.hpp"

#include <algorithm>
#include <stdexcept>
#ifdef TRACKDYN_SIMD_X86
#include <emmintrin.h>
#endif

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
struct NoHook {
    double operator()(int, double yw) const { return yw; }
};
// Node i's w row (DOF d) receives hook(d, chain value) (called for the nodes in order): the
// chain value plus the node's link terms, added in registers.
template <bool Add, class Hook = NoHook>
TRACKDYN_SIMD_INLINE void chain(const Eigen::Matrix4d& m, const int* node_dof, int nn,
                                const double* x, double* y, int i0 = 0, int i1 = -1,
                                Hook&& hook = Hook{}) {
    if (i1 < 0) i1 = nn; // nodes [i0, i1)
    auto put = [&](int d, double yw, double yt) {
        yw = hook(d, yw);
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

namespace {
struct UniformData {
    const Eigen::Matrix4d* ma;
    const int* nd;
    int nn, period;
    SumOperator::Seat seat;
};
} // namespace

namespace {
// Nodes [i0, i1): A's chain, and at each period's first node (the rail seat, DOF d) its links:
// A's 1x1 block a1 on the sleeper row d + o, B's link b2 between d and d + o and B's 1x1 block
// b1 on d + o. The sums are those of the blocked kernel, in its order: the seat row gets
// chain + f, the sleeper row ((0 + a1 x) - f) + b1 z. Inside the chain a node's two rows are one
// pair of lanes (each lane the scalar chain's products and sums in the same order), and f enters
// the w lane only.
TRACKDYN_SIMD_INLINE void uniform(const UniformData& s, int i0, int i1, const double* __restrict x,
                                  const double* __restrict z, double* __restrict y) {
    const int p = s.period, o = s.seat.o, nn = s.nn;
    const double ka = s.seat.a1, kb = s.seat.b2, kc = s.seat.b1;
    int c = i0 % p;
    auto link = [&](int d) { // the seat's links; returns f
        const double zs = z[d + o];
        const double f = kb * (z[d] - zs);
        y[d + o] = ((0.0 + ka * x[d + o]) - f) + kc * zs;
        return f;
    };
    auto seat = [&](int d, double yw) {
        if (c == 0) yw += link(d);
        c = c + 1 == p ? 0 : c + 1;
        return yw;
    };
    const Eigen::Matrix4d& m = *s.ma;
    if (i0 == 0) chain<false>(m, s.nd, nn, x, y, 0, 1, seat);
    const int ib = i0 > 1 ? i0 : 1, ie = i1 < nn - 1 ? i1 : nn - 1;
#ifdef TRACKDYN_SIMD_X86
    const __m128d L0 = _mm_set_pd(m(3, 0), m(2, 0)), L1 = _mm_set_pd(m(3, 1), m(2, 1));
    const __m128d D0 = _mm_set_pd(m(3, 2) + m(1, 0), m(2, 2) + m(0, 0)),
                  D1 = _mm_set_pd(m(3, 3) + m(1, 1), m(2, 3) + m(0, 1));
    const __m128d R0 = _mm_set_pd(m(1, 2), m(0, 2)), R1 = _mm_set_pd(m(1, 3), m(0, 3));
    const int* nd = s.nd;
    for (int i = ib; i < ie; ++i) {
        const int l = nd[i - 1], d = nd[i], r = nd[i + 1];
        const __m128d xl = _mm_loadu_pd(x + l), xd = _mm_loadu_pd(x + d), xr = _mm_loadu_pd(x + r);
        const __m128d sl = _mm_add_pd(_mm_mul_pd(L0, _mm_unpacklo_pd(xl, xl)),
                                      _mm_mul_pd(L1, _mm_unpackhi_pd(xl, xl)));
        const __m128d sd = _mm_add_pd(_mm_mul_pd(D0, _mm_unpacklo_pd(xd, xd)),
                                      _mm_mul_pd(D1, _mm_unpackhi_pd(xd, xd)));
        const __m128d sr = _mm_add_pd(_mm_mul_pd(R0, _mm_unpacklo_pd(xr, xr)),
                                      _mm_mul_pd(R1, _mm_unpackhi_pd(xr, xr)));
        __m128d out = _mm_add_pd(_mm_add_pd(sl, sd), sr);
        if (c == 0) out = _mm_add_sd(out, _mm_set_sd(link(d)));
        c = c + 1 == p ? 0 : c + 1;
        _mm_storeu_pd(y + d, out);
    }
#else
    chain<false>(m, s.nd, nn, x, y, ib, ie, seat);
#endif
    if (i1 == nn) chain<false>(m, s.nd, nn, x, y, nn - 1, nn, seat);
}
void uniform_baseline(const UniformData& s, int i0, int i1, const double* x, const double* z,
                      double* y) {
    uniform(s, i0, i1, x, z, y);
}
TRACKDYN_SIMD_AVX2 void uniform_avx2(const UniformData& s, int i0, int i1, const double* x,
                                     const double* z, double* y) {
    uniform(s, i0, i1, x, z, y);
}
} // namespace

namespace {
// The entries of `list` by node (stable): node i's are idx[start[i] .. start[i + 1]). False when
// an entry's rows belong to two nodes.
template <class T, class Rows>
bool by_node(const std::vector<T>& list, const std::vector<int>& node_of_row, int nn, Rows rows,
             std::vector<int>& start, std::vector<int>& idx) {
    start.assign(static_cast<std::size_t>(nn) + 1, 0);
    std::vector<int> node(list.size());
    for (std::size_t e = 0; e < list.size(); ++e) {
        const auto [r0, r1] = rows(list[e]);
        node[e] = node_of_row[r0];
        if (node_of_row[r1] != node[e]) return false;
        ++start[node[e] + 1];
    }
    for (int i = 0; i < nn; ++i) start[i + 1] += start[i];
    idx.assign(list.size(), 0);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < list.size(); ++e) idx[fill[node[e]]++] = static_cast<int>(e);
    return true;
}
} // namespace

void SumOperator::find_period(const std::vector<int>& node_of_row) {
    if (!b_.e4_.empty()) return; // B's chain would make the per-node pass a fused M + C kernel
    const int nn = static_cast<int>(a_.node_dof_.size());
    const auto& nd = a_.node_dof_;
    using E2 = BlockOperator::E2;
    using E1 = BlockOperator::E1;
    auto rows2 = [](const E2& e) { return std::pair{e.d[0], e.d[1]}; };
    auto rows1 = [](const E1& e) { return std::pair{e.d, e.d}; };
    auto rows0 = [](int d) { return std::pair{d, d}; };
    std::vector<int> s_off, i_off, s_a2, i_a2, s_a1, i_a1, s_b2, i_b2, s_b1, i_b1;
    if (!by_node(a_.off_chain_, node_of_row, nn, rows0, s_off, i_off) ||
        !by_node(a_.e2_, node_of_row, nn, rows2, s_a2, i_a2) ||
        !by_node(a_.e1_, node_of_row, nn, rows1, s_a1, i_a1) ||
        !by_node(b_.e2_, node_of_row, nn, rows2, s_b2, i_b2) ||
        !by_node(b_.e1_, node_of_row, nn, rows1, s_b1, i_b1))
        return;
    // Node i's entries equal node j's, at the same offsets from each node's first DOF.
    auto same = [&](int i, int j) {
        auto eq = [&](const std::vector<int>& st, const std::vector<int>& ix, auto&& equal) {
            if (st[i + 1] - st[i] != st[j + 1] - st[j]) return false;
            for (int q = 0; q < st[i + 1] - st[i]; ++q)
                if (!equal(ix[st[i] + q], ix[st[j] + q])) return false;
            return true;
        };
        const int di = nd[i], dj = nd[j];
        auto eq2 = [&](const std::vector<E2>& l) {
            return [&](int p, int q) {
                return l[p].k == l[q].k && l[p].d[0] - di == l[q].d[0] - dj &&
                       l[p].d[1] - di == l[q].d[1] - dj;
            };
        };
        auto eq1 = [&](const std::vector<E1>& l) {
            return [&](int p, int q) { return l[p].k == l[q].k && l[p].d - di == l[q].d - dj; };
        };
        const auto& off = a_.off_chain_;
        return eq(s_off, i_off, [&](int p, int q) { return off[p] - di == off[q] - dj; }) &&
               eq(s_a2, i_a2, eq2(a_.e2_)) && eq(s_a1, i_a1, eq1(a_.e1_)) &&
               eq(s_b2, i_b2, eq2(b_.e2_)) && eq(s_b1, i_b1, eq1(b_.e1_));
    };
    int period = 0;
    for (int p = 1; p <= std::min(nn, 64) && period == 0; ++p) {
        bool ok = true;
        for (int i = p; i < nn && ok; ++i) ok = same(i, i % p);
        if (ok) period = p;
    }
    if (period == 0) return;
    // The rail-seat pattern (a sleeper under the period's first node, as on the benchmarks' and
    // the paper's NBS track): the period's other nodes have no links; the first has
    // one off-chain row d + o, A's 1x1 block there, B's link from d to it and B's 1x1 block there.
    for (int c = 1; c < period; ++c)
        if (s_off[c + 1] != s_off[c] || s_a2[c + 1] != s_a2[c] || s_a1[c + 1] != s_a1[c] ||
            s_b2[c + 1] != s_b2[c] || s_b1[c + 1] != s_b1[c])
            return;
    if (s_off[1] != 1 || s_a2[1] != 0 || s_a1[1] != 1 || s_b2[1] != 1 || s_b1[1] != 1) return;
    const int d = nd[0], o = a_.off_chain_[i_off[0]] - d;
    const auto& ea = a_.e1_[i_a1[0]];
    const auto& eb = b_.e2_[i_b2[0]];
    const auto& ec = b_.e1_[i_b1[0]];
    if (o <= 1 || ea.d - d != o || eb.d[0] != d || eb.d[1] - d != o || ec.d - d != o) return;
    seat_ = {o, ea.k, eb.k, ec.k};
    period_ = period;
    uniform_ = true;
}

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
    find_period(node_of_row);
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
    const UniformData us{s.ma, s.nd, s.nn, period_, seat_};
    auto run = [&](int k0, int k1) {
        if (uniform_) {
            const int i0 = k0 > 0 ? blocks_[k0 - 1].node_end : 0, i1 = blocks_[k1 - 1].node_end;
            if (avx2)
                uniform_avx2(us, i0, i1, x, z, y);
            else
                uniform_baseline(us, i0, i1, x, z, y);
        } else if (avx2) {
            sum_avx2(s, k0, k1, x, z, y);
        } else {
            sum_baseline(s, k0, k1, x, z, y);
        }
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
