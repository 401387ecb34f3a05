/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::pressureSolvers::isph

Description
    Incompressible SPH by projection (Cummins & Rudman 1999; Shao & Lo
    2003; Lind et al. 2012 with the cloud's shifting), the Poisson equation
    solved to a tolerance by a Krylov method (Eigen). A step: v* = v + dt a
    (non-pressure); the compression it predicts,
        e_i = dt Drho_i/Dt(v*) + densityInvariance (rho_i - rho0)
    (below rho0 only where the kernel is full, div r >= 0.95 d: a kernel
    short of neighbours is not fluid to pull together); p with A p = e;
    v = v* - dt grad p/rho (the cloud's pressure pass), x += dt v.
    `operator`:
      - consistent (default): A the density change of the pressure pass
        itself (continuity of the monaghan gradient, walls through their
        extrapolated pressure), applied matrix-free (matrixFreeSolve),
        BiCGSTAB with its exact diagonal (the implicit solvers' factor):
        the density the step leaves is rho0 to the tolerance;
      - laplacian: the Shao & Lo / Morris Laplacian assembled as an Eigen
        sparse matrix (pressurePoisson), -div(grad p/rho) = e/(rho dt^2),
        the walls as a Neumann condition dp/dn = rho g.n, solved by
        BiCGSTAB (diagonal or ILU) or CG (no walls), with the difference
        pressure gradient. Cheaper per iteration; the Laplacian is not the
        pass's operator, and the 4a dam break compresses 20-30 % with it.
    p = 0 where div r is below freeSurface d (the free surface, Lind et
    al. 2012), unless the particle is compressed and not alone; a fluid
    with no free surface holds p = 0 at its particle farthest against g,
    or without gravity at the particle of the lowest last pressure (the
    gauge), its right-hand side less its mean. The pressure is not
    clamped at 0 (a clamp after the solve makes the warm-started steps
    diverge).

        pressureSolver
        {
            type            isph;
            operator        consistent;  // or laplacian
            tolerance       1e-3;      // relative residual |r|/|b| (laplacian: 1e-6)
            maxIterations   1000;
            maxCappedSteps  5;         // capped solves in a row: stop
            freeSurface     0.75;      // of d: Lind et al.'s 1.5 in 2D
            densityInvariance 1;       // 0: the divergence-free source alone
            // laplacian only:
            solver          BiCGSTAB;  // or CG (no walls: a symmetric matrix)
            preconditioner  diagonal;  // ILU (BiCGSTAB), incompleteCholesky (CG)
            pressureGradient difference;  // consistent: monaghan
            CFL             0.4;       // and referenceSpeed: incompressibleSolver
        }

    Serial only: Eigen's vectors span one processor (dfsph and iisph run
    in parallel).

SourceFiles
    isph.C

\*---------------------------------------------------------------------------*/

#ifndef pressureSolvers_isph_H
#define pressureSolvers_isph_H

#include "incompressibleSolver.H"
#include "cappedSolveStop.H"
#include "pressurePoisson.H"
#include "pairForces.H"

namespace Foam
{
namespace pressureSolvers
{

class isph
:
    public incompressibleSolver
{
public:

    //- The Poisson equation's operator
    enum class operatorType { consistent, laplacian };
    static const Enum<operatorType> operatorNames;

private:

    //- div r over d at and above which a kernel counts as full (a lattice
    //  at h = 1.3 dx: 0.974)
    static constexpr scalar fullKernel = 0.95;

    const operatorType operator_;
    const scalar freeSurface_;
    const sphPasses::pressureGradientForm pressureGradient_;
    const scalar tolerance_;
    const label maxIterations_;
    const scalar densityInvariance_;
    pressurePoisson poisson_;
    cappedSolveStop cappedStop_;

    //- Work arrays
    scalarField drhodt_;
    scalarField rate_;
    scalarField divr_;
    scalarField source_;
    boolList dirichlet_;

    //- No free surface this step: one particle holds p = 0
    bool gauge_;
    vectorField ap_;

    //- Statistics
    label nSteps_;
    label iterations_, maxIterationsUsed_, capped_;
    scalar sumResidual_, sumSurface_;
    double assemblySeconds_, solveSeconds_;

    //- The free surface and the gauge: which particles hold p = 0
    void markDirichlet();

    //- p from the assembled Laplacian (source_: its right-hand side)
    label solveLaplacian(scalarField& p, scalar& residual);

    //- p from the consistent operator (source_: the compression)
    label solveConsistent(const scalar dt, scalarField& p, scalar& residual);

public:

    TypeName("isph");

    isph(const dictionary& dict, sphCloud& cloud);

    virtual void start();
    virtual void step(const scalar dt);
    virtual void describe(Ostream& os) const;
    virtual void summary(Ostream& os) const;
};

} // End namespace pressureSolvers
} // End namespace Foam

#endif
