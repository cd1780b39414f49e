"""One factorisation, several right-hand sides: CHOLMOD (scikit-sparse, nested dissection) when it
is installed and the matrix is positive definite, else SuperLU (scipy), which on these 3D layers
is several times slower (more fill with its column ordering)."""
import scipy.sparse.linalg as spla

try:
    from sksparse.cholmod import cholesky, CholmodNotPositiveDefiniteError
except ImportError:  # pragma: no cover - depends on the machine
    cholesky = None


def factor(A):
    """A sparse symmetric (csc); returns solve(b)."""
    if cholesky is not None:
        try:
            return cholesky(A)
        except CholmodNotPositiveDefiniteError:
            pass
    return spla.splu(A).solve


def backend():
    return "cholmod" if cholesky is not None else "superlu"
