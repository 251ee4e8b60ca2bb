#include "solver/banded.hpp"

#include <algorithm>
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

void BandedLDLT::compute(const Eigen::SparseMatrix<double>& A) {
    n_ = static_cast<int>(A.rows());
    p_ = std::max(1, half_bandwidth(A));
    const int n = n_, p = p_;
    L_.assign(static_cast<std::size_t>(n) * p, 0.0);
    std::vector<double> D(n, 0.0);
    // Lower triangle of A into the band rows (L_ doubles as the work array).
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            const int i = static_cast<int>(it.row());
            if (i == j)
                D[i] += it.value();
            else if (i > j)
                L_[static_cast<std::size_t>(i) * p + (j - i + p)] += it.value();
        }
    // Row-by-row LDL^T: L_ij = (A_ij - sum_k L_ik D_k L_jk) / D_j, D_i = A_ii - sum_k L_ik^2 D_k.
    std::vector<double> w(p);
    for (int i = 0; i < n; ++i) {
        double* Li = &L_[static_cast<std::size_t>(i) * p];
        const int j0 = std::max(0, i - p);
        for (int j = j0; j < i; ++j) {
            const double* Lj = &L_[static_cast<std::size_t>(j) * p];
            double s = Li[j - i + p];
            for (int k = std::max(j0, j - p); k < j; ++k) s -= Li[k - i + p] * D[k] * Lj[k - j + p];
            Li[j - i + p] = s / D[j];
        }
        double d = D[i];
        for (int k = j0; k < i; ++k) d -= Li[k - i + p] * Li[k - i + p] * D[k];
        if (!(d > 0))
            throw std::runtime_error("banded LDL^T: pivot " + std::to_string(i) + " is " +
                                     std::to_string(d) + " (the matrix is not positive definite)");
        D[i] = d;
    }
    dinv_.resize(n);
    for (int i = 0; i < n; ++i) dinv_[i] = 1.0 / D[i];
}

void BandedLDLT::solve_in_place(double* x) const {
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
    // Diagonal.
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

BandedSym::BandedSym(const Eigen::SparseMatrix<double>& A, int p)
    : n_(static_cast<int>(A.rows())), p_(p) {
    lo_.assign(static_cast<std::size_t>(n_) * p_, 0.0);
    d_.assign(n_, 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            const int i = static_cast<int>(it.row());
            if (i == j)
                d_[i] += it.value();
            else if (i > j) {
                if (i - j > p_) throw std::logic_error("BandedSym: entry outside the band");
                lo_[static_cast<std::size_t>(i) * p_ + (j - i + p_)] += it.value();
            }
        }
}

void BandedSym::multiply(const double* x, double* y) const {
    const int n = n_, p = p_;
    for (int i = 0; i < n; ++i) y[i] = d_[i] * x[i];
    for (int i = 0; i < n; ++i) {
        const double* a = &lo_[static_cast<std::size_t>(i) * p];
        const int k0 = std::max(0, p - i);
        double s = 0;
        for (int k = k0; k < p; ++k) {
            const int j = i - p + k;
            s += a[k] * x[j];
            y[j] += a[k] * x[i];
        }
        y[i] += s;
    }
}

void BandedSym::multiply2(const BandedSym& A, const double* x, const BandedSym& B, const double* z,
                          double* y) {
    if (A.n_ != B.n_ || A.p_ != B.p_) throw std::logic_error("BandedSym::multiply2: shapes differ");
    const int n = A.n_, p = A.p_;
    for (int i = 0; i < n; ++i) y[i] = A.d_[i] * x[i] + B.d_[i] * z[i];
    for (int i = 0; i < n; ++i) {
        const double* a = &A.lo_[static_cast<std::size_t>(i) * p];
        const double* b = &B.lo_[static_cast<std::size_t>(i) * p];
        const int k0 = std::max(0, p - i);
        double s = 0;
        const double xi = x[i], zi = z[i];
        for (int k = k0; k < p; ++k) {
            const int j = i - p + k;
            s += a[k] * x[j] + b[k] * z[j];
            y[j] += a[k] * xi + b[k] * zi;
        }
        y[i] += s;
    }
}

} // namespace trackdyn::solver
