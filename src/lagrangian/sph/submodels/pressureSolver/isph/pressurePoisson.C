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
#include <vector>
#include <cfenv>
#include <cmath>

#include "pressurePoisson.H"
#include "boundaryModel.H"
#include "bonetLok.H"

const Foam::Enum<Foam::pressurePoisson::solverType>
Foam::pressurePoisson::solverNames
({
    { solverType::BiCGSTAB, "BiCGSTAB" },
    { solverType::CG, "CG" },
});

const Foam::Enum<Foam::pressurePoisson::preconditionerType>
Foam::pressurePoisson::preconditionerNames
({
    { preconditionerType::diagonal, "diagonal" },
    { preconditionerType::ILU, "ILU" },
    { preconditionerType::incompleteCholesky, "incompleteCholesky" },
});


// Row-major: Eigen's sparse matrix-vector product, the Krylov solvers'
// inner loop, runs on the OpenMP threads only in this storage order
struct Foam::pressurePoisson::system
{
    Eigen::SparseMatrix<double, Eigen::RowMajor> A;
    Eigen::VectorXd b;
};


namespace
{

using namespace Foam;

// The particle a neighbour index stands for (periodic ghosts: their source)
inline label owner(const sphFluidState& s, const label j)
{
    return j < s.size() ? j : s.ghostSource[j - s.size()];
}

// -8 m_j (r . grad W)/((rho_i + rho_j)^2 (r^2 + eta^2)) with
// r . grad W = g r^2, g = (dW/dr)/r
inline scalar coefficient
(
    const scalar mj,
    const scalar rhoSum,
    const scalar g,
    const scalar r2,
    const scalar eta2
)
{
    return -8*mj*g*r2/(sqr(rhoSum)*(r2 + eta2));
}


template<class Solver>
label runSolver
(
    Solver& solver,
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& A,
    const Eigen::VectorXd& b,
    Eigen::VectorXd& x,
    const scalar tolerance,
    const label maxIterations,
    scalar& residual
)
{
    // Eigen's breakdown checks may divide by zero on the way: OpenFOAM's
    // floating-point traps are held over the solve, and the caller checks
    // that what comes out is finite
    fenv_t traps;
    feholdexcept(&traps);
    solver.setTolerance(tolerance);
    solver.setMaxIterations(maxIterations);
    solver.compute(A);
    x = solver.solveWithGuess(b, x);
    residual = solver.info() == Eigen::NumericalIssue ? NAN : solver.error();
    const label it = solver.iterations();
    feclearexcept(FE_ALL_EXCEPT);
    fesetenv(&traps);
    return it;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pressurePoisson::pressurePoisson
(
    const solverType solver,
    const preconditionerType preconditioner,
    const scalar tolerance,
    const label maxIterations
)
:
    sys_(new system),
    solver_(solver),
    preconditioner_(preconditioner),
    tolerance_(tolerance),
    maxIterations_(maxIterations)
{}


Foam::pressurePoisson::~pressurePoisson() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pressurePoisson::positionDivergence
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const bool walls,
    const scalar rho0,
    scalarField& divr
)
{
    // sum_j V_j (r_j - r_i) . grad W_ij: the moment matrix's trace
    symmTensorField M;
    gradientCorrectionModels::bonetLok::momentMatrix(s, W, walls, rho0, M);
    divr = tr(M);
}


void Foam::pressurePoisson::assemble
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const boundaryModel* walls,
    const vector& g,
    const boolList& dirichlet,
    const scalarField& source,
    const scalarField& p
)
{
    const label n = s.size();

    row_.setSize(n);
    label nRows = 0;
    for (label i = 0; i < n; ++i) row_[i] = dirichlet[i] ? -1 : nRows++;
    particle_.setSize(nRows);
    for (label i = 0; i < n; ++i) if (row_[i] >= 0) particle_[row_[i]] = i;

    // Each wall particle's pressure stencil, once for all its fluid pairs
    const label nb = walls ? s.xb.size() : 0;
    std::vector<std::vector<std::pair<label, scalar>>> stencil(nb);
    std::vector<scalar> offset(nb, 0);
    #pragma omp parallel for schedule(dynamic, 64)
    for (label b = 0; b < nb; ++b)
    {
        offset[b] = walls->wallPressureStencil
        (
            s, W, b, g,
            [&](label f, scalar w) { stencil[b].emplace_back(owner(s, f), w); }
        );
    }

    // Each row's entries at its own offset: the rows fill in parallel
    std::vector<label> start(nRows + 1, 0);
    #pragma omp parallel for schedule(static)
    for (label r = 0; r < nRows; ++r)
    {
        const label i = particle_[r];
        label count = 1 + s.fluidNbr.end(i) - s.fluidNbr.begin(i);
        for (label k = s.wallNbr.begin(i); walls && k < s.wallNbr.end(i); ++k)
        {
            count += stencil[s.wallNbr[k]].size();
        }
        start[r + 1] = count;
    }
    for (label r = 0; r < nRows; ++r) start[r + 1] += start[r];

    std::vector<Eigen::Triplet<double>> entries(start[nRows]);
    sys_->b.resize(nRows);
    #pragma omp parallel for schedule(dynamic, 256)
    for (label r = 0; r < nRows; ++r)
    {
        const label i = particle_[r];
        const scalar eta2 = 0.01*sqr(s.h[i]);
        label e = start[r] + 1;
        scalar diag = 0;
        scalar rhs = source[i];

        // Coefficient c on p_j: into the matrix, or (Dirichlet) the rhs
        auto add = [&](const label j, const scalar c)
        {
            if (row_[j] >= 0) entries[e++] = {r, row_[j], -c};
            else rhs += c*p[j];
        };

        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const scalar c = coefficient
            (
                s.m[j], s.rho[i] + s.rho[j], s.gradW[k],
                magSqr(s.x[i] - s.x[j]), eta2
            );
            diag += c;
            add(owner(s, j), c);
        }
        for (label k = s.wallNbr.begin(i); walls && k < s.wallNbr.end(i); ++k)
        {
            const label b = s.wallNbr[k];
            const scalar r2 = magSqr(s.x[i] - s.xb[b]);
            if (r2 < VSMALL) continue;
            const scalar rb = sqrt(r2);
            const scalar c = coefficient
            (
                s.mb[b], s.rho[i] + s.rhob[b], W.dWdr(rb, s.h[i], s.hb[b])/rb,
                r2, eta2
            );
            // p_b = sum_f w_f p_f + offset_b
            diag += c;
            rhs += c*offset[b];
            for (const auto& fw : stencil[b]) add(fw.first, c*fw.second);
        }
        entries[start[r]] = {r, r, diag};
        // Unused slots (a wall pair at distance 0) add nothing
        for (; e < start[r + 1]; ++e) entries[e] = {r, r, 0};
        sys_->b[r] = rhs;
    }

    // Repeated (row, column) pairs (a stencil's particle that is also a
    // neighbour) are summed
    sys_->A.resize(nRows, nRows);
    sys_->A.setFromTriplets(entries.begin(), entries.end());
}


Foam::label Foam::pressurePoisson::nNonZeros() const
{
    return sys_->A.nonZeros();
}


Foam::label Foam::pressurePoisson::solve(scalarField& p, scalar& residual) const
{
    const label nRows = particle_.size();
    residual = 0;
    if (!nRows) return 0;

    Eigen::VectorXd x(nRows);
    forAll(particle_, r) x[r] = p[particle_[r]];

    using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
    const Matrix& A = sys_->A;
    const Eigen::VectorXd& b = sys_->b;
    label it = 0;
    if (solver_ == solverType::CG)
    {
        // Lower|Upper: the whole matrix, so that the product runs threaded
        if (preconditioner_ == preconditionerType::incompleteCholesky)
        {
            Eigen::ConjugateGradient
            <
                Matrix, Eigen::Lower|Eigen::Upper,
                Eigen::IncompleteCholesky<double, Eigen::Lower|Eigen::Upper>
            > solver;
            it = runSolver(solver, A, b, x, tolerance_, maxIterations_, residual);
        }
        else
        {
            Eigen::ConjugateGradient<Matrix, Eigen::Lower|Eigen::Upper> solver;
            it = runSolver(solver, A, b, x, tolerance_, maxIterations_, residual);
        }
    }
    else if (preconditioner_ == preconditionerType::ILU)
    {
        Eigen::BiCGSTAB<Matrix, Eigen::IncompleteLUT<double>> solver;
        it = runSolver(solver, A, b, x, tolerance_, maxIterations_, residual);
    }
    else
    {
        Eigen::BiCGSTAB<Matrix> solver;
        it = runSolver(solver, A, b, x, tolerance_, maxIterations_, residual);
    }
    forAll(particle_, r) p[particle_[r]] = x[r];
    return it;
}
