#pragma once
// Internal to the physics library: a sparse symmetric factorisation with a fixed pattern, either
// CHOLMOD's supernodal LL^T (when built with PLANNER_HAVE_CHOLMOD; dense BLAS kernels on the
// supernodes, ~3-4x faster than a simplicial factorisation with an optimised BLAS such as
// OpenBLAS) or Eigen's SimplicialLDLT (always available; also factorises indefinite matrices).
// The CHOLMOD and BLAS headers stay in the .cpp, so the dependency is private to planner_common.
#include <memory>

#include <Eigen/SparseCore>

namespace planner::physics::detail {

class SparseCholesky {
public:
    // supernodal: use CHOLMOD when available; ignored (simplicial) without PLANNER_HAVE_CHOLMOD.
    explicit SparseCholesky(bool supernodal);
    ~SparseCholesky();
    SparseCholesky(const SparseCholesky&) = delete;
    SparseCholesky& operator=(const SparseCholesky&) = delete;

    // A: n x n, lower triangle of a symmetric matrix, compressed; the pattern must stay the same
    // from one call to the next (it is analysed on the first). False when A could not be
    // factorised (not positive definite for LL^T, a zero pivot for LDL^T).
    bool factorize(const Eigen::SparseMatrix<double>& A);
    // x = A^-1 b (n). Only after a successful factorize.
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
    // X = A^-1 B (n x m): one pass over the factor for all columns (the solves are memory-bound).
    void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X);
    bool isSupernodal() const;  // which path factorises

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace planner::physics::detail
