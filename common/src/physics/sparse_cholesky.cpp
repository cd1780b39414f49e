#include "sparse_cholesky.h"

#include <Eigen/SparseCholesky>

#ifdef PLANNER_HAVE_CHOLMOD
#include <dlfcn.h>

#include <Eigen/CholmodSupport>
#endif

namespace planner::physics::detail {

namespace {
#ifdef PLANNER_HAVE_CHOLMOD
// OpenBLAS (when it is the system BLAS) starts a thread pool sized to the machine. Results must
// not depend on the thread count and the solver's supernodes are too small to gain from threads,
// so it is set to one thread. The environment variable OPENBLAS_NUM_THREADS would be read when
// the library loads, before any code of ours runs, hence the call; looked up at run time because
// the BLAS behind libblas.so.3 may be another implementation (reference BLAS has one thread).
// The setting is process-wide (OpenBLAS has no per-call thread count in Debian 12's 0.3.21).
void singleThreadedBlas() {
    static const bool done = [] {
        using SetThreads = void (*)(int);
        if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(1);
        return true;
    }();
    (void)done;
}

// CHOLMOD's supernodal factorisation opens OpenMP regions with a fixed team of 4 (clearing and
// scattering into each supernode). On a 2-core machine shared with other work the team only spins
// and contends: measured 8587 vertices 611-755 ms wall with it, 332-372 ms with OpenMP serial.
// Setting max-active-levels to 0 makes every region inactive (one thread); it is a per-thread ICV
// in libgomp (GCC >= 11), set for the duration of a call and restored, so no other thread or
// later OpenMP use of the caller is affected. The loops it serialises only copy and zero, so the
// factor is bitwise the same either way. Looked up at run time: libgomp comes with CHOLMOD, we
// do not link an OpenMP runtime ourselves.
class SerialOpenMp {
public:
    SerialOpenMp() {
        const Fns& f = fns();
        if (f.get && f.set) saved_ = f.get(), f.set(0);
    }
    ~SerialOpenMp() {
        if (saved_ >= 0) fns().set(saved_);
    }
    SerialOpenMp(const SerialOpenMp&) = delete;
    SerialOpenMp& operator=(const SerialOpenMp&) = delete;

private:
    struct Fns {
        int (*get)() = nullptr;
        void (*set)(int) = nullptr;
    };
    static const Fns& fns() {
        static const Fns f = [] {
            Fns r;
            r.get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
            r.set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
            return r;
        }();
        return f;
    }
    int saved_ = -1;
};
#endif
}  // namespace

struct SparseCholesky::Impl {
    bool supernodal = false;
    bool analysed = false;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
#ifdef PLANNER_HAVE_CHOLMOD
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
#endif
};

SparseCholesky::SparseCholesky(bool supernodal) : impl_(std::make_unique<Impl>()) {
#ifdef PLANNER_HAVE_CHOLMOD
    impl_->supernodal = supernodal;
    if (supernodal) singleThreadedBlas();
    // Silent: CHOLMOD prints to stdout, which the CLI keeps for JSON; a failed factorisation is an
    // answer (info() != Success), not news.
    impl_->llt.cholmod().print = 0;
#else
    (void)supernodal;
#endif
}

SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::isSupernodal() const { return impl_->supernodal; }

bool SparseCholesky::factorize(const Eigen::SparseMatrix<double>& A) {
    Impl& m = *impl_;
#ifdef PLANNER_HAVE_CHOLMOD
    if (m.supernodal) {
        const SerialOpenMp serial;
        if (!m.analysed) m.llt.analyzePattern(A), m.analysed = true;
        m.llt.factorize(A);
        return m.llt.info() == Eigen::Success;
    }
#endif
    if (!m.analysed) m.ldlt.analyzePattern(A), m.analysed = true;
    m.ldlt.factorize(A);
    return m.ldlt.info() == Eigen::Success;
}

void SparseCholesky::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
#ifdef PLANNER_HAVE_CHOLMOD
    if (impl_->supernodal) {
        const SerialOpenMp serial;
        x = impl_->llt.solve(b);
        return;
    }
#endif
    x = impl_->ldlt.solve(b);
}

void SparseCholesky::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) {
#ifdef PLANNER_HAVE_CHOLMOD
    if (impl_->supernodal) {
        const SerialOpenMp serial;
        X = impl_->llt.solve(B);
        return;
    }
#endif
    X = impl_->ldlt.solve(B);
}

}  // namespace planner::physics::detail
