/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

// Eigen before OpenFOAM's headers: neither then sees the other's macros
#include <Eigen/Sparse>
#include <Eigen/IterativeLinearSolvers>
#include <cfenv>
#include <cmath>

#include "matrixFreeSolve.H"

namespace
{

// The operator as Eigen's solvers see it (Eigen's matrix-free example:
// a wrapper with the traits of a sparse matrix and its own product)
class sphOperator;

} // End anonymous namespace

namespace Eigen
{
namespace internal
{
    template<>
    struct traits<sphOperator> : public traits<SparseMatrix<double>> {};
}
}

namespace
{

using ApplyFunction = std::function<void(const Foam::scalarField&, Foam::scalarField&)>;

class sphOperator
:
    public Eigen::EigenBase<sphOperator>
{
public:

    typedef double Scalar;
    typedef double RealScalar;
    typedef int StorageIndex;
    enum
    {
        ColsAtCompileTime = Eigen::Dynamic,
        MaxColsAtCompileTime = Eigen::Dynamic,
        IsRowMajor = false
    };

    Eigen::Index n;
    const ApplyFunction* apply;

    Eigen::Index rows() const { return n; }
    Eigen::Index cols() const { return n; }

    template<class Rhs>
    Eigen::Product<sphOperator, Rhs, Eigen::AliasFreeProduct>
    operator*(const Eigen::MatrixBase<Rhs>& x) const
    {
        return Eigen::Product<sphOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
    }
};


// Jacobi preconditioning by a given 1/diagonal
class inverseDiagonal
{
public:

    Eigen::VectorXd invDiag;

    inverseDiagonal() {}
    template<class M> explicit inverseDiagonal(const M&) {}
    template<class M> inverseDiagonal& analyzePattern(const M&) { return *this; }
    template<class M> inverseDiagonal& factorize(const M&) { return *this; }
    template<class M> inverseDiagonal& compute(const M&) { return *this; }

    template<class Rhs>
    Eigen::VectorXd solve(const Rhs& b) const
    {
        return invDiag.cwiseProduct(b);
    }

    Eigen::ComputationInfo info() { return Eigen::Success; }
};

} // End anonymous namespace


namespace Eigen
{
namespace internal
{
    template<class Rhs>
    struct generic_product_impl<sphOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    :
        generic_product_impl_base<sphOperator, Rhs, generic_product_impl<sphOperator, Rhs>>
    {
        typedef typename Product<sphOperator, Rhs>::Scalar Scalar;

        template<class Dest>
        static void scaleAndAddTo
        (
            Dest& dst,
            const sphOperator& A,
            const Rhs& rhs,
            const Scalar& alpha
        )
        {
            Foam::scalarField x(A.n), y(A.n);
            for (Eigen::Index k = 0; k < A.n; ++k) x[k] = rhs(k);
            (*A.apply)(x, y);
            for (Eigen::Index k = 0; k < A.n; ++k) dst(k) += alpha*y[k];
        }
    };
}
}


Foam::label Foam::matrixFreeSolve
(
    const ApplyFunction& apply,
    const scalarField& invDiag,
    const scalarField& b,
    scalarField& x,
    const scalar tolerance,
    const label maxIterations,
    scalar& residual
)
{
    const label n = b.size();
    residual = 0;
    if (!n) return 0;
    sphOperator A;
    A.n = n;
    A.apply = &apply;
    Eigen::VectorXd bv(n), xv(n);
    for (label k = 0; k < n; ++k) { bv[k] = b[k]; xv[k] = x[k]; }

    fenv_t traps;
    feholdexcept(&traps);
    Eigen::BiCGSTAB<sphOperator, inverseDiagonal> solver;
    solver.preconditioner().invDiag.resize(n);
    for (label k = 0; k < n; ++k) solver.preconditioner().invDiag[k] = invDiag[k];
    solver.setTolerance(tolerance);
    solver.setMaxIterations(maxIterations);
    solver.compute(A);
    const Eigen::VectorXd guess(xv);
    xv = solver.solveWithGuess(bv, guess);
    label it = solver.iterations();
    if (solver.info() == Eigen::NumericalIssue || !xv.allFinite())
    {
        // A breakdown of BiCGSTAB's recurrence: once more from zero
        xv = solver.solveWithGuess(bv, Eigen::VectorXd::Zero(n));
        it += solver.iterations();
    }
    residual =
        solver.info() == Eigen::NumericalIssue || !xv.allFinite()
      ? NAN : solver.error();
    feclearexcept(FE_ALL_EXCEPT);
    fesetenv(&traps);

    for (label k = 0; k < n; ++k) x[k] = xv[k];
    return it;
}
