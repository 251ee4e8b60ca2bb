#pragma once
// A matrix-free operator built from the same element blocks that assemble() hands out:
// y = sum_blocks P_b^T B_b P_b x, with identical blocks stored once. The rail's element matrices
// are the same for every element, so the operator streams only the vectors, not a matrix: the
// Newmark right-hand side (M x + C z) costs a fraction of a banded product (bench/RESULTS.md).
#include "fem/track.hpp"

#include <Eigen/Core>
#include <vector>

namespace trackdyn::fem {

class BlockOperator {
public:
    // Collects the blocks of the matrices `which` (e.g. {Matrix::M} or {Matrix::C}).
    BlockOperator(const TrackModel& model, Matrix which);
    // y += A x
    void apply_add(const double* x, double* y) const;
    // y = A x (y need not be initialised: saves clearing it first)
    void apply(const double* x, double* y) const;
    int blocks() const { return static_cast<int>(e4_.size() + e2_.size() + e1_.size()); }

private:
    friend class SumOperator;
    void apply_blocks(const double* x, double* y) const; // the general 4x4 loop
    void apply_chain(const double* x, double* y, bool add) const;
    void apply_links(const double* x, double* y) const; // the 2x2 and 1x1 blocks, y +=
    int n_ = 0;
    std::vector<int> off_chain_; // DOFs that the chain does not write (for apply)

public: // the blocks' layout, for the kernels
    struct E4 {
        int d[4];
        int m; // index into m4_
    };
    struct E2 {
        int d[2];
        double k; // the 2x2 block is k [[1, -1], [-1, 1]] (a Kelvin link)
    };
    struct E1 {
        int d;
        double k;
    };

private:
    // When the 4x4 blocks are one matrix on a chain of elements (a uniform rail), the product is
    // gathered node by node (no scattered stores): node_dof_[i] is node i's first DOF.
    bool chain_ = false;
    std::vector<int> node_dof_;
    std::vector<Eigen::Matrix4d> m4_;
    std::vector<E4> e4_;
    std::vector<E2> e2_;
    std::vector<E1> e1_;
};

// y = A x + B z in one traversal, bit for bit what A.apply(x, y); B.apply_add(z, y) gives. The
// track is cut between bays into blocks of about 64 rail nodes that no link crosses; block by
// block, A's chain, A's links, B's chain and B's links are applied, so that each row receives its
// terms in the same order as in the two passes while the block's stretch of the vectors stays in
// the L1 cache, and the operator's cost per step is one call. When A is not a chain, or B has
// 4x4 blocks that do not form the same chain, it falls back to the two passes (and a track whose
// links cross every bay, a ballast shear coupling, is one block).
class SumOperator {
public:
    SumOperator(const BlockOperator& a, const BlockOperator& b);
    void apply(const double* x, const double* z, double* y) const;
    // The same, with x and z produced while it runs: before each block's products, ready(r0, r1)
    // is called for the rows [r0, r1) of x and z that the block reads and that were not offered
    // before (in order, each row once, all rows by the end). y's rows are written only after
    // ready has offered them, so y may be the buffer that ready reads its input from.
    // (A plain function and its context, so that a call allocates nothing.)
    using Ready = void (*)(void* context, int r0, int r1);
    void apply(const double* x, const double* z, double* y, Ready ready, void* context) const;
    bool fused() const { return fused_; }
    int block_count() const { return static_cast<int>(blocks_.size()); }
    // A track of equal bays whose B has no 4x4 blocks and whose links are the rail seat's (per
    // bay: a sleeper row below the bay's first rail node, its mass in A, the pad link from the
    // node's w row to it and the sleeper's support in B, the same coefficients in every bay):
    // the links are then applied inside the chain's node loop, in registers, instead of a pass
    // over the scattered lists, with the same terms in the same order in each row.
    bool uniform() const { return uniform_; }
    int period() const { return period_; } // rail nodes per bay (0 when not uniform)
    struct Seat {
        int o;             // the sleeper row's offset from the rail-seat node's first DOF
        double a1, b2, b1; // A's 1x1 block, B's link, B's 1x1 block
    };

    // The ends of block k's ranges (each begins where block k - 1's ends).
    struct Block {
        int node_end, off_end;              // chain nodes, off-chain rows
        int a2_end, a1_end, b2_end, b1_end; // A's 2x2 and 1x1 links, B's
    };

private:
    bool fused_ = false;
    BlockOperator a_, b_;
    bool b_chain_ = false;
    std::vector<Block> blocks_;
    std::vector<int> ready_end_; // rows of x and z block k reads: [0, ready_end_[k])
    void find_period(const std::vector<int>& node_of_row);
    bool uniform_ = false;
    int period_ = 0;
    Seat seat_{};
};

} // namespace trackdyn::fem
