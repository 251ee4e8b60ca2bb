#include "solver/banded.hpp"

#include "fem/simd.hpp"
#include "solver/banded_spike.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace trackdyn::solver {

int half_bandwidth(const Eigen::SparseMatrix<double>& A) {
    int p = 0;
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
            p = std::max(p, std::abs(static_cast<int>(it.row()) - j));
    return p;
}

namespace {
// Row-by-row LDL^T in place on n rows of the band layout (row i: A(i, i-p .. i-1), zero-padded
// before row 0; D: the diagonal): L_ij = (A_ij - sum_k L_ik D_k L_jk) / D_j, D_i = A_ii -
// sum_k L_ik^2 D_k. Returns the first row whose pivot is not positive, or -1.
int factor_rows(int n, int p, double* L, double* D) {
    for (int i = 0; i < n; ++i) {
        double* Li = L + static_cast<std::size_t>(i) * p;
        const int j0 = std::max(0, i - p);
        for (int j = j0; j < i; ++j) {
            const double* Lj = L + static_cast<std::size_t>(j) * p;
            double s = Li[j - i + p];
            for (int k = std::max(j0, j - p); k < j; ++k) s -= Li[k - i + p] * D[k] * Lj[k - j + p];
            Li[j - i + p] = s / D[j];
        }
        double d = D[i];
        for (int k = j0; k < i; ++k) d -= Li[k - i + p] * Li[k - i + p] * D[k];
        D[i] = d;
        if (!(d > 0)) return i;
    }
    return -1;
}

[[noreturn]] void not_positive(int row, double d) {
    throw std::runtime_error("banded LDL^T: pivot " + std::to_string(row) + " is " +
                             std::to_string(d) + " (the matrix is not positive definite)");
}

using Sparse = Eigen::SparseMatrix<double>;
// Calls f(i, j, value) for each stored entry of the lower triangle (i >= j).
template <class F> void lower_entries(const Sparse& A, F&& f) {
    for (int j = 0; j < A.outerSize(); ++j)
        for (Sparse::InnerIterator it(A, j); it; ++it)
            if (static_cast<int>(it.row()) >= j) f(static_cast<int>(it.row()), j, it.value());
}
} // namespace

void BandedLDLT::compute(const Eigen::SparseMatrix<double>& A, Order order) {
    spike_.reset();
    if (order == Order::Spike) {
        if (BandedSpike::applies(static_cast<int>(A.rows()), std::max(1, half_bandwidth(A)))) {
            compute(A, Order::Standard);
            spike_ = std::make_shared<const BandedSpike>(A);
            return;
        }
        order = Order::Twisted;
    }
    n_ = static_cast<int>(A.rows());
    p_ = std::max(1, half_bandwidth(A));
    const int n = n_, p = p_;
    const auto P = static_cast<std::size_t>(p);
    m_ = nb_ = 0;
    Lb_.clear();
    dinvb_.clear();
    Lss_.clear();
    dinvs_.clear();
    if (order == Order::Standard || p > 12 || n < 3 * p + 1) {
        L_.assign(static_cast<std::size_t>(n) * P, 0.0);
        std::vector<double> D(static_cast<std::size_t>(n), 0.0);
        lower_entries(A, [&](int i, int j, double v) {
            if (i == j)
                D[i] += v;
            else
                L_[i * P + (j - i + p)] += v;
        });
        const int bad = factor_rows(n, p, L_.data(), D.data());
        if (bad >= 0) not_positive(bad, D[bad]);
        dinv_.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) dinv_[i] = 1.0 / D[i];
        return;
    }
    // Twisted: top rows [0, m), middle [m, m+p), bottom [m+p, n) (nb = n-m-p rows, nb - m is 0
    // or 1). The top chain and the middle rows' coupling to it are the first m+p rows of the
    // standard factor of the first block A[0, m+p); the bottom likewise from the trailing block
    // A[m, n) in reversed order. The middle block's own matrix is what is left of A_ss after both
    // eliminations (its Schur complement), factorised densely.
    const int m = (n - p) / 2, nb = n - p - m;
    m_ = m;
    nb_ = nb;
    const int nt = m + p; // rows of each leading block
    std::vector<double> Lt(static_cast<std::size_t>(nt) * P, 0.0), Dt(nt, 0.0);
    std::vector<double> Lr(static_cast<std::size_t>(nt + (nb - m)) * P, 0.0), Dr(nt + nb - m, 0.0);
    std::vector<double> S(P * P, 0.0);
    lower_entries(A, [&](int i, int j, double v) {
        if (i < nt) {
            if (i == j)
                Dt[i] += v;
            else
                Lt[i * P + (j - i + p)] += v;
        }
        if (j >= m) { // in reversed order i -> n-1-i, the entry (i, j) is (n-1-j, n-1-i), lower
            const int ri = n - 1 - i, rj = n - 1 - j;
            if (i == j)
                Dr[ri] += v;
            else
                Lr[rj * P + (ri - rj + p)] += v;
        }
        if (i >= m && i < m + p && j >= m) {
            S[(i - m) * P + (j - m)] += v;
            if (i != j) S[(j - m) * P + (i - m)] += v;
        }
    });
    int bad = factor_rows(m, p, Lt.data(), Dt.data());
    if (bad >= 0) not_positive(bad, Dt[bad]);
    bad = factor_rows(nb, p, Lr.data(), Dr.data());
    if (bad >= 0) not_positive(n - 1 - bad, Dr[bad]);
    // The middle rows' L entries in the top and bottom columns (the fill stays within p columns
    // on each side): row i of the band layout, the columns before the middle block.
    auto couple = [p](std::vector<double>& L, const std::vector<double>& D, int first) {
        for (int i = first; i < first + p; ++i) {
            double* Li = &L[static_cast<std::size_t>(i) * p];
            for (int j = i - p; j < first; ++j) {
                const double* Lj = &L[static_cast<std::size_t>(j) * p];
                double s = Li[j - i + p];
                for (int k = std::max(i - p, j - p); k < j; ++k)
                    s -= Li[k - i + p] * D[k] * Lj[k - j + p];
                Li[j - i + p] = s / D[j];
            }
            for (int j = first; j < i; ++j) Li[j - i + p] = 0; // the middle block's own entries
        }
    };
    couple(Lt, Dt, m);
    couple(Lr, Dr, nb);
    // Schur complement: S -= L_s. D L_s.^T over both sides' coupling.
    auto schur = [&](const std::vector<double>& L, const std::vector<double>& D, int first,
                     bool reversed) {
        for (int a = 0; a < p; ++a)
            for (int b = 0; b < p; ++b) {
                const int ia = first + a, ib = first + b;
                double s = 0;
                for (int c = first - p; c < first; ++c) {
                    const int ka = c - ia + p, kb = c - ib + p;
                    if (ka >= 0 && kb >= 0)
                        s += L[static_cast<std::size_t>(ia) * p + ka] * D[c] *
                             L[static_cast<std::size_t>(ib) * p + kb];
                }
                const int sa = reversed ? p - 1 - a : a, sb = reversed ? p - 1 - b : b;
                S[sa * P + sb] -= s;
            }
    };
    schur(Lt, Dt, m, false);
    schur(Lr, Dr, nb, true);
    // Dense LDL^T of S.
    Lss_.assign(P * P, 0.0);
    dinvs_.resize(P);
    std::vector<double> Ds(P);
    for (int i = 0; i < p; ++i) {
        for (int j = 0; j < i; ++j) {
            double s = S[i * P + j];
            for (int k = 0; k < j; ++k) s -= Lss_[i * P + k] * Ds[k] * Lss_[j * P + k];
            Lss_[i * P + j] = s / Ds[j];
        }
        double d = S[i * P + i];
        for (int k = 0; k < i; ++k) d -= Lss_[i * P + k] * Lss_[i * P + k] * Ds[k];
        if (!(d > 0)) not_positive(m + i, d);
        Ds[i] = d;
        Lss_[i * P + i] = 1;
        dinvs_[i] = 1.0 / d;
    }
    // Keep m + p rows of each chain (the last p: the coupling rows), 1 / D for the chain's own.
    Lt.resize(static_cast<std::size_t>(nt) * P);
    L_ = std::move(Lt);
    dinv_.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) dinv_[i] = 1.0 / Dt[i];
    Lb_ = std::move(Lr);
    dinvb_.resize(static_cast<std::size_t>(nb));
    for (int i = 0; i < nb; ++i) dinvb_[i] = 1.0 / Dr[i];
}

// Generic substitution (any bandwidth).
void BandedLDLT::solve_any(double* x) const {
    const int n = n_, p = p_;
    const double* L = L_.data();
    // Forward: L y = b (rows of L are contiguous; the first p rows are zero-padded on the left).
    for (int i = 0; i < std::min(p, n); ++i) {
        double s = x[i];
        for (int k = p - i; k < p; ++k) s -= L[static_cast<std::size_t>(i) * p + k] * x[i - p + k];
        x[i] = s;
    }
    for (int i = p; i < n; ++i) {
        const double* Li = L + static_cast<std::size_t>(i) * p;
        const double* xi = x + i - p;
        double s = 0;
        for (int k = 0; k < p; ++k) s += Li[k] * xi[k];
        x[i] -= s;
    }
    for (int i = 0; i < n; ++i) x[i] *= dinv_[i];
    // Backward: L^T x = z, column-oriented on the rows of L.
    for (int i = n - 1; i >= p; --i) {
        const double* Li = L + static_cast<std::size_t>(i) * p;
        double* xi = x + i - p;
        const double xv = x[i];
        for (int k = 0; k < p; ++k) xi[k] -= Li[k] * xv;
    }
    for (int i = std::min(p, n) - 1; i >= 0; --i) {
        const double xv = x[i];
        for (int k = p - i; k < p; ++k) x[i - p + k] -= L[static_cast<std::size_t>(i) * p + k] * xv;
    }
}

namespace {
// The same with the bandwidth known at compile time: the inner loops unroll, and the forward
// sweep folds the diagonal scaling in; only the term in x[i-1] is on the critical path.
template <int P>
TRACKDYN_SIMD_INLINE void solve_fixed(int n, const double* L, const double* di, double* x) {
    // x[-P..-1] are treated as 0: the padded first rows of L are zero, so a small head loop
    // with explicit bounds suffices.
    for (int i = 0; i < P && i < n; ++i) {
        double s = x[i];
        for (int k = P - i; k < P; ++k) s -= L[i * P + k] * x[i - P + k];
        x[i] = s;
    }
    for (int i = P; i < n; ++i) {
        const double* Li = L + static_cast<std::size_t>(i) * P;
        const double* xi = x + i - P;
        double s = 0;
        for (int k = 0; k < P - 1; ++k) s += Li[k] * xi[k];
        x[i] = (x[i] - s) - Li[P - 1] * xi[P - 1];
    }
    for (int i = 0; i < n; ++i) x[i] *= di[i];
    for (int i = n - 1; i >= P; --i) {
        const double* Li = L + static_cast<std::size_t>(i) * P;
        double* xi = x + i - P;
        const double xv = x[i];
        for (int k = 0; k < P; ++k) xi[k] -= Li[k] * xv;
    }
    for (int i = std::min(P, n) - 1; i >= 0; --i) {
        const double xv = x[i];
        for (int k = P - i; k < P; ++k) x[i - P + k] -= L[i * P + k] * xv;
    }
}

// The twisted substitution: the top chain (rows 0..m-1, forward downwards) and the bottom
// chain (its rows in reversed order r, x[n-1-r]) run in one loop, two independent dependency
// chains. The last P values of each chain stay in registers (w[k] = x[i-P+k] forward, x[i+1+k]
// backward), so that only the term in the neighbour is on the critical path and no value goes
// through a store and a reload. Each chain does the standard kernel's operations in the same
// order on its rows (the top chain's factor rows are the standard factor's to the last bit).
struct TwistedFactor {
    int n, m, nb;
    const double *Lt, *dt, *Lb, *db, *Lss, *ds;
};

template <int P> struct Chain {
    double w[P];
    TRACKDYN_SIMD_INLINE void clear() {
        for (int k = 0; k < P; ++k) w[k] = 0;
    }
    // Forward row with L's row Li: returns y = b - sum_k Li[k] w[k] and shifts it in.
    TRACKDYN_SIMD_INLINE double forward(const double* Li, double b) {
        double s = 0;
#pragma GCC unroll 16
        for (int k = 0; k < P - 1; ++k) s += Li[k] * w[k];
        const double y = (b - s) - Li[P - 1] * w[P - 1];
#pragma GCC unroll 16
        for (int k = 0; k < P - 1; ++k) w[k] = w[k + 1];
        w[P - 1] = y;
        return y;
    }
    // Backward row i: x_i = z_i d_i - sum_{k=P..1} L(i+k, i) x_{i+k}, L(i+k, i) = L[(i+k) P + P-k].
    TRACKDYN_SIMD_INLINE double backward(const double* L, int i, double zd) {
        double x = zd;
#pragma GCC unroll 16
        for (int k = P; k >= 1; --k)
            x -= L[static_cast<std::size_t>(i + k) * P + (P - k)] * w[k - 1];
#pragma GCC unroll 16
        for (int k = P - 1; k >= 1; --k) w[k] = w[k - 1];
        w[0] = x;
        return x;
    }
};

template <int P> TRACKDYN_SIMD_INLINE void solve_twisted(const TwistedFactor& f, double* x) {
    const int n = f.n, m = f.m, nb = f.nb;
    double* xb = x + (n - 1); // bottom row r is xb[-r]
    Chain<P> top, bot;
    top.clear();
    bot.clear();
    for (int i = 0; i < m; ++i) {
        x[i] = top.forward(f.Lt + static_cast<std::size_t>(i) * P, x[i]);
        xb[-i] = bot.forward(f.Lb + static_cast<std::size_t>(i) * P, xb[-i]);
    }
    for (int i = m; i < nb; ++i)
        xb[-i] = bot.forward(f.Lb + static_cast<std::size_t>(i) * P, xb[-i]);
    // The middle block: its rows' coupling to both chains (whose last P values are top.w, bot.w),
    // its own forward, scaling and backward.
    double* xs = x + m;
    double ys[P];
    for (int k = 0; k < P; ++k) {
        const double* Lt = f.Lt + static_cast<std::size_t>(m + k) * P;
        const double* Lb = f.Lb + static_cast<std::size_t>(nb + P - 1 - k) * P;
        double s = xs[k];
        // Row m+k's entry j is in column m+k-P+j, that is top.w[j+k] (the rest of its entries
        // are in the middle block); likewise for the bottom row nb+P-1-k.
        for (int j = 0; j < P - k; ++j) s -= Lt[j] * top.w[j + k];
        for (int j = 0; j <= k; ++j) s -= Lb[j] * bot.w[j + P - 1 - k];
        for (int j = 0; j < k; ++j) s -= f.Lss[k * P + j] * ys[j];
        ys[k] = s;
    }
    for (int k = P - 1; k >= 0; --k) {
        double s = ys[k] * f.ds[k];
        for (int j = k + 1; j < P; ++j) s -= f.Lss[j * P + k] * xs[j];
        xs[k] = s;
    }
    // Backward, outwards from the middle block: top from m-1 down, bottom from nb-1 down.
    for (int k = 0; k < P; ++k) {
        top.w[k] = xs[k];         // x[m + k]
        bot.w[k] = xs[P - 1 - k]; // bottom row nb + k is x[m + P - 1 - k]
    }
    for (int r = nb - 1; r >= m; --r) xb[-r] = bot.backward(f.Lb, r, xb[-r] * f.db[r]);
    for (int i = m - 1; i >= 0; --i) {
        x[i] = top.backward(f.Lt, i, x[i] * f.dt[i]);
        xb[-i] = bot.backward(f.Lb, i, xb[-i] * f.db[i]);
    }
}

// false: no kernel for this bandwidth.
TRACKDYN_SIMD_INLINE bool solve_switch(int p, int n, const double* L, const double* di, double* x) {
    switch (p) {
    case 1:
        return solve_fixed<1>(n, L, di, x), true;
    case 2:
        return solve_fixed<2>(n, L, di, x), true;
    case 3:
        return solve_fixed<3>(n, L, di, x), true;
    case 4:
        return solve_fixed<4>(n, L, di, x), true;
    case 5:
        return solve_fixed<5>(n, L, di, x), true;
    case 6:
        return solve_fixed<6>(n, L, di, x), true;
    case 7:
        return solve_fixed<7>(n, L, di, x), true;
    case 8:
        return solve_fixed<8>(n, L, di, x), true;
    case 9:
        return solve_fixed<9>(n, L, di, x), true;
    case 10:
        return solve_fixed<10>(n, L, di, x), true;
    case 11:
        return solve_fixed<11>(n, L, di, x), true;
    case 12:
        return solve_fixed<12>(n, L, di, x), true;
    default:
        return false;
    }
}
TRACKDYN_SIMD_INLINE bool twisted_switch(int p, const TwistedFactor& f, double* x) {
    switch (p) {
    case 1:
        return solve_twisted<1>(f, x), true;
    case 2:
        return solve_twisted<2>(f, x), true;
    case 3:
        return solve_twisted<3>(f, x), true;
    case 4:
        return solve_twisted<4>(f, x), true;
    case 5:
        return solve_twisted<5>(f, x), true;
    case 6:
        return solve_twisted<6>(f, x), true;
    case 7:
        return solve_twisted<7>(f, x), true;
    case 8:
        return solve_twisted<8>(f, x), true;
    case 9:
        return solve_twisted<9>(f, x), true;
    case 10:
        return solve_twisted<10>(f, x), true;
    case 11:
        return solve_twisted<11>(f, x), true;
    case 12:
        return solve_twisted<12>(f, x), true;
    default:
        return false;
    }
}
bool solve_baseline(int p, int n, const double* L, const double* di, double* x) {
    return solve_switch(p, n, L, di, x);
}
TRACKDYN_SIMD_AVX2 bool solve_avx2(int p, int n, const double* L, const double* di, double* x) {
    return solve_switch(p, n, L, di, x);
}
bool twisted_baseline(int p, const TwistedFactor& f, double* x) {
    return twisted_switch(p, f, x);
}
TRACKDYN_SIMD_AVX2 bool twisted_avx2(int p, const TwistedFactor& f, double* x) {
    return twisted_switch(p, f, x);
}
} // namespace

void BandedLDLT::solve_in_place(double* x) const {
    if (spike_) return spike_->solve_in_place(x);
    const bool avx2 = fem::simd::current() == fem::simd::Isa::Avx2;
    if (m_ > 0) { // twisted (p <= 12)
        const TwistedFactor f{n_,           m_,         nb_,           L_.data(),
                              dinv_.data(), Lb_.data(), dinvb_.data(), Lss_.data(),
                              dinvs_.data()};
        avx2 ? twisted_avx2(p_, f, x) : twisted_baseline(p_, f, x);
        return;
    }
    const bool done = avx2 ? solve_avx2(p_, n_, L_.data(), dinv_.data(), x)
                           : solve_baseline(p_, n_, L_.data(), dinv_.data(), x);
    if (!done) solve_any(x);
}

BandedLDLT::Range BandedLDLT::solve_unit_column(int d, double rel_cut, double* x) const {
    if (d < 0 || d >= n_) throw std::out_of_range("solve_unit_column: DOF outside the matrix");
    return m_ > 0 ? column_twisted(d, rel_cut, x) : column_standard(d, rel_cut, x);
}

BandedLDLT::Range BandedLDLT::column_standard(int d, double rel_cut, double* x) const {
    const int n = n_, p = p_;
    const double* L = L_.data();
    const double* di = dinv_.data();
    const int quiet = 4 * p;
    const double stop = 1e-3 * rel_cut;
    // Forward, L z = e_d: z_i = 0 for i < d, z_d = 1, then until 4p consecutive rows are
    // negligible against z_d scaled like the result (z_i / D_i against 1 / D_d).
    x[d] = 1;
    int f = d + 1, small = 0;
    const double fwd_ref = di[d];
    for (; f < n && small < quiet; ++f) {
        const double* Li = L + static_cast<std::size_t>(f) * p;
        double s = 0;
        for (int k = std::max(0, d - f + p); k < p; ++k) s += Li[k] * x[f - p + k];
        x[f] = -s;
        small = std::abs(s * di[f]) <= stop * fwd_ref ? small + 1 : 0;
    }
    // x[d..f) holds z; the diagonal scaling, then backward, L^T x = z, from f - 1 down.
    for (int i = d; i < f; ++i) x[i] *= di[i];
    double peak = 0;
    int b = f; // x[b..f) is final
    small = 0;
    for (int i = f - 1; i >= 0; --i) {
        // Row i of L^T: x_i -= sum_{k = i+1}^{i+p} L(k, i) x_k, with L(k, i) = L_[k p + i - k + p].
        double s = i >= d ? x[i] : 0.0;
        for (int k = i + 1; k <= std::min(i + p, f - 1); ++k)
            s -= L[static_cast<std::size_t>(k) * p + (i - k + p)] * x[k];
        x[i] = s;
        b = i;
        peak = std::max(peak, std::abs(s));
        if (i < d) {
            small = std::abs(s) <= stop * peak ? small + 1 : 0;
            if (small >= quiet) break;
        }
    }
    // Trim to the entries above rel_cut of the peak, keeping d inside.
    const double cut = rel_cut * peak;
    int lo = b, hi = f;
    while (lo < d && std::abs(x[lo]) <= cut) x[lo++] = 0;
    while (hi > d + 1 && std::abs(x[hi - 1]) <= cut) x[--hi] = 0;
    return {lo, hi};
}

// The same on the twisted factor, in each chain's own order (the bottom chain's index r is row
// n-1-r). A column whose forward sweep dies out inside its chain is the standard case; one that
// reaches the middle block carries on through it, and the backward sweeps then run outwards from
// the middle block into both chains, each until 4p consecutive entries are negligible.
BandedLDLT::Range BandedLDLT::column_twisted(int d, double rel_cut, double* x) const {
    const int n = n_, p = p_, m = m_, nb = nb_;
    const int quiet = 4 * p;
    const double stop = 1e-3 * rel_cut;
    struct View {
        const double* L;
        const double* di;
        int len, p;
        double* x0;
        std::ptrdiff_t dir;
        double& at(int r) const { return x0[dir * r]; }
        double l(int row, int k) const { return L[static_cast<std::size_t>(row) * p + k]; }
    };
    const View top{L_.data(), dinv_.data(), m, p, x, 1};
    const View bot{Lb_.data(), dinvb_.data(), nb, p, x + (n - 1), -1};
    double peak = 0;
    // Forward in chain c from its row q (z_q = 1); returns the end f (rows [q, f) computed).
    auto forward = [&](const View& c, int q, bool& crossed) {
        c.at(q) = 1;
        int f = q + 1, small = 0;
        const double ref = c.di[q];
        for (; f < c.len && small < quiet; ++f) {
            double s = 0;
            for (int k = std::max(0, q - f + p); k < p; ++k) s += c.l(f, k) * c.at(f - p + k);
            c.at(f) = -s;
            small = std::abs(s * c.di[f]) <= stop * ref ? small + 1 : 0;
        }
        crossed = small < quiet;
        return f;
    };
    // Backward in chain c from row f-1 down: z_i = x_i for i >= q, 0 below; terms from rows up
    // to lim (>= len: the middle rows, already final). Returns the lowest row written.
    auto backward = [&](const View& c, int q, int f, int lim) {
        int b = f, small = 0;
        for (int i = f - 1; i >= 0; --i) {
            double s = i >= q ? c.at(i) : 0.0;
            for (int k = i + 1; k <= std::min(i + p, lim); ++k) s -= c.l(k, i - k + p) * c.at(k);
            c.at(i) = s;
            b = i;
            peak = std::max(peak, std::abs(s));
            if (i < q) {
                small = std::abs(s) <= stop * peak ? small + 1 : 0;
                if (small >= quiet) break;
            }
        }
        return b;
    };
    auto scale = [&](const View& c, int q, int f) {
        for (int i = q; i < f; ++i) c.at(i) *= c.di[i];
    };
    // The middle block: ys from the coupling to a chain (or e_k0), its own forward from k0, the
    // scaling and backward into x[m .. m+p).
    double ys[12] = {};
    auto couple_in = [&](const View& c, bool is_top) {
        for (int kc = 0; kc < p; ++kc) {
            double s = 0;
            for (int j = 0; j < p - kc; ++j) s += c.l(c.len + kc, j) * c.at(c.len + kc - p + j);
            ys[is_top ? kc : p - 1 - kc] -= s;
        }
    };
    auto middle = [&](int k0) {
        for (int k = k0 + 1; k < p; ++k)
            for (int j = k0; j < k; ++j) ys[k] -= Lss_[static_cast<std::size_t>(k) * p + j] * ys[j];
        for (int k = p - 1; k >= 0; --k) {
            double s = ys[k] * dinvs_[k];
            for (int j = k + 1; j < p; ++j)
                s -= Lss_[static_cast<std::size_t>(j) * p + k] * x[m + j];
            x[m + k] = s;
            peak = std::max(peak, std::abs(s));
        }
    };
    int lo = 0, hi = 0;
    if (d >= m && d < m + p) {
        ys[d - m] = 1;
        middle(d - m);
        lo = backward(top, m, m, m + p - 1);
        hi = n - backward(bot, nb, nb, nb + p - 1);
    } else {
        const bool in_top = d < m;
        const View& a = in_top ? top : bot;
        const View& o = in_top ? bot : top;
        const int q = in_top ? d : n - 1 - d;
        bool crossed = false;
        const int f = forward(a, q, crossed);
        int ba = 0, bo = 0;
        if (!crossed) {
            scale(a, q, f);
            ba = backward(a, q, f, f - 1);
            lo = in_top ? ba : n - f;
            hi = in_top ? f : n - ba;
        } else {
            couple_in(a, in_top);
            scale(a, q, f);
            middle(0);
            ba = backward(a, q, a.len, a.len + p - 1);
            bo = backward(o, o.len, o.len, o.len + p - 1);
            lo = in_top ? ba : bo;
            hi = n - (in_top ? bo : ba);
        }
    }
    // Trim to the entries above rel_cut of the peak, keeping d inside.
    const double cut = rel_cut * peak;
    while (lo < d && std::abs(x[lo]) <= cut) x[lo++] = 0;
    while (hi > d + 1 && std::abs(x[hi - 1]) <= cut) x[--hi] = 0;
    return {lo, hi};
}

namespace {
// Complex products and quotients written out: std::complex's operators guard against NaN and
// infinite parts (C99 Annex G) with a library call per division, which dominated the factor.
using cplx = std::complex<double>;
inline cplx mul(cplx a, cplx b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline cplx inv(cplx d) { // 1 / d for a finite, non-zero d
    const double s = 1.0 / (d.real() * d.real() + d.imag() * d.imag());
    return {d.real() * s, -d.imag() * s};
}

// P > 0: the bandwidth known at compile time (the loops unroll); P = 0: p at run time.
template <int P> bool complex_factor(int n, int p_rt, cplx* L) {
    const int p = P > 0 ? P : p_rt, w = p + 1;
    std::vector<cplx> dinv(static_cast<std::size_t>(n)), t(static_cast<std::size_t>(p));
    // Row by row: with t_k = L_ik d_k, L_ij = (A_ij - sum_k t_k L_jk) / d_j, d_i = A_ii - sum t_k
    // L_ik.
    for (int i = 0; i < n; ++i) {
        cplx* Li = L + static_cast<std::size_t>(i) * w;
        const int j0 = std::max(0, i - p);
        for (int j = j0; j < i; ++j) {
            const cplx* Lj = L + static_cast<std::size_t>(j) * w;
            cplx s = Li[j - i + p];
            for (int k = std::max(j0, j - p); k < j; ++k) s -= mul(t[k - i + p], Lj[k - j + p]);
            t[j - i + p] = s; // L_ij d_j
            Li[j - i + p] = mul(s, dinv[j]);
        }
        cplx d = Li[p];
        for (int k = j0; k < i; ++k) d -= mul(t[k - i + p], Li[k - i + p]);
        // |d| <= 1e-13 |A_ii| (squared; also catches NaN)
        if (!(std::norm(d) > 1e-26 * std::norm(Li[p]))) return false;
        dinv[i] = inv(d);
        Li[p] = dinv[i];
    }
    return true;
}

// Two right-hand sides at a time where there are two: independent chains overlap.
template <int P, int R> void complex_solve(int n, int p_rt, const cplx* L, cplx* x, int ld) {
    const int p = P > 0 ? P : p_rt, w = p + 1;
    for (int i = 0; i < n; ++i) {
        const cplx* Li = L + static_cast<std::size_t>(i) * w;
        for (int r = 0; r < R; ++r) {
            cplx* xr = x + static_cast<std::ptrdiff_t>(r) * ld;
            cplx s = xr[i];
            for (int k = std::max(0, p - i); k < p; ++k) s -= mul(Li[k], xr[i - p + k]);
            xr[i] = s;
        }
    }
    for (int r = 0; r < R; ++r) {
        cplx* xr = x + static_cast<std::ptrdiff_t>(r) * ld;
        for (int i = 0; i < n; ++i) xr[i] = mul(xr[i], L[static_cast<std::size_t>(i) * w + p]);
    }
    for (int i = n - 1; i >= 0; --i) {
        const cplx* Li = L + static_cast<std::size_t>(i) * w;
        for (int r = 0; r < R; ++r) {
            cplx* xr = x + static_cast<std::ptrdiff_t>(r) * ld;
            const cplx xv = xr[i];
            for (int k = std::max(0, p - i); k < p; ++k) xr[i - p + k] -= mul(Li[k], xv);
        }
    }
}
} // namespace

bool ComplexBandedLDLT::factor(int n, int p, std::vector<cplx> band) {
    n_ = n;
    p_ = p;
    L_ = std::move(band);
    switch (p) {
    case 4:
        return complex_factor<4>(n, p, L_.data());
    case 5:
        return complex_factor<5>(n, p, L_.data());
    case 6:
        return complex_factor<6>(n, p, L_.data());
    default:
        return complex_factor<0>(n, p, L_.data());
    }
}

void ComplexBandedLDLT::solve(cplx* x, int columns, int ld) const {
    int c = 0;
    for (; c + 1 < columns; c += 2) {
        cplx* xc = x + static_cast<std::ptrdiff_t>(c) * ld;
        switch (p_) {
        case 4:
            complex_solve<4, 2>(n_, p_, L_.data(), xc, ld);
            break;
        case 5:
            complex_solve<5, 2>(n_, p_, L_.data(), xc, ld);
            break;
        case 6:
            complex_solve<6, 2>(n_, p_, L_.data(), xc, ld);
            break;
        default:
            complex_solve<0, 2>(n_, p_, L_.data(), xc, ld);
        }
    }
    if (c < columns)
        complex_solve<0, 1>(n_, p_, L_.data(), x + static_cast<std::ptrdiff_t>(c) * ld, ld);
}

std::vector<double> lower_band(const Eigen::SparseMatrix<double>& A, int p) {
    const int n = static_cast<int>(A.rows()), w = p + 1;
    std::vector<double> b(static_cast<std::size_t>(n) * w, 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            const int i = static_cast<int>(it.row());
            if (std::abs(i - j) > p) throw std::logic_error("lower_band: entry outside the band");
            if (i >= j) b[static_cast<std::size_t>(i) * w + (j - i + p)] += it.value();
        }
    return b;
}

BandedSym::BandedSym(const Eigen::SparseMatrix<double>& A, int p)
    : n_(static_cast<int>(A.rows())), p_(p) {
    const int w = 2 * p_ + 1;
    row_.assign(static_cast<std::size_t>(n_) * w, 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            const int i = static_cast<int>(it.row());
            if (std::abs(i - j) > p_) throw std::logic_error("BandedSym: entry outside the band");
            row_[static_cast<std::size_t>(i) * w + (j - i + p_)] += it.value();
        }
}

namespace {
// y = A x on full band rows of width 2P+1; the interior rows have no bounds checks and two
// accumulators, so that consecutive rows overlap in the pipeline.
template <int P>
void band_rows(int n, const double* __restrict rows, const double* __restrict x,
               double* __restrict y) {
    constexpr int w = 2 * P + 1;
    auto edge = [&](int i) {
        const double* a = rows + static_cast<std::size_t>(i) * w;
        double s = 0;
        for (int k = std::max(0, P - i); k < std::min(w, n - i + P); ++k) s += a[k] * x[i - P + k];
        y[i] = s;
    };
    for (int i = 0; i < std::min(P, n); ++i) edge(i);
    for (int i = P; i < n - P; ++i) {
        const double* a = rows + static_cast<std::size_t>(i) * w;
        const double* xi = x + i - P;
        double s0 = 0, s1 = 0;
        for (int k = 0; k + 1 < w; k += 2) {
            s0 += a[k] * xi[k];
            s1 += a[k + 1] * xi[k + 1];
        }
        if constexpr (w % 2 == 1) s0 += a[w - 1] * xi[w - 1];
        y[i] = s0 + s1;
    }
    for (int i = std::max(P, n - P); i < n; ++i) edge(i);
}
} // namespace

void BandedSym::multiply(const double* x, double* y) const {
    const int n = n_, p = p_, w = 2 * p + 1;
    switch (p) {
    case 1:
        return band_rows<1>(n, row_.data(), x, y);
    case 2:
        return band_rows<2>(n, row_.data(), x, y);
    case 3:
        return band_rows<3>(n, row_.data(), x, y);
    case 4:
        return band_rows<4>(n, row_.data(), x, y);
    case 5:
        return band_rows<5>(n, row_.data(), x, y);
    case 6:
        return band_rows<6>(n, row_.data(), x, y);
    case 7:
        return band_rows<7>(n, row_.data(), x, y);
    case 8:
        return band_rows<8>(n, row_.data(), x, y);
    default:
        break;
    }
    for (int i = 0; i < n; ++i) {
        const double* a = &row_[static_cast<std::size_t>(i) * w];
        const int k0 = std::max(0, p - i), k1 = std::min(w, n - i + p);
        double s = 0;
        for (int k = k0; k < k1; ++k) s += a[k] * x[i - p + k];
        y[i] = s;
    }
}

} // namespace trackdyn::solver
