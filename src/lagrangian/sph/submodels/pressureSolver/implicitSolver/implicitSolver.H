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
    Foam::implicitSolver

Description
    The incompressible pressure solvers' common part (dfsph: Bender &
    Koschier 2015, 2017; iisph: Ihmsen et al. 2014). A step: [divergence
    solve on v (dfsph)]; a = non-pressure accelerations; v* = v + dt a;
    density solve on v*; x += dt v; neighbours, h, density, alpha at x.
    Each solve is Jacobi on the pressure Poisson equation, p_i += omega e_i
    alpha_i/dt^2 (p_i >= 0), e_i the predicted compression (or dt Drho_i/Dt),
        alpha_i = rho_i^2/(|sum_j m_j gradW_ij + sum_b m_b gradW_ib|^2
                           + sum_j m_i m_j |gradW_ij|^2)
    (DFSPH's factor; IISPH's a_ii written out), dp applied by the cloud's
    pressure pass (adami2012's walls: without the body force), warm-started
    from warmStart (0.5) of the last pressure, stopped on the mean error over rho0 (at
    least 2 density, 1 divergence iterations) or at maxIterations.
    `projected`: where p_i > 0 the error counts both ways, omega below the
    lattice's Jacobi bound (tests/analysis/jacobiBound.py); `monotone`
    (SPlisHSPlasH): p only grows, a column at rest keeps too much. Below
    divergenceDensity rho0 (a kernel not full) no divergence solve. p, the
    step's pressure, is pDensity + pDivergence, both written for restarts.
    The case checks and the flow CFL step are incompressibleSolver's.
    Measured: src/lagrangian/sph/README.md, "Pressure solvers".

        pressureSolver
        {
            type                dfsph;  // or iisph
            tolerance           5e-4;   // mean compression, density solve
            divergenceTolerance 1e-3;   // dfsph: mean dt Drho/Dt/rho0
            divergenceDensity   0.6;    // dfsph: no divergence solve below
            maxIterations       100;    // each solve's cap
            maxCappedSteps      5;      // capped density solves in a row: stop
            warmStart           0.5;    // share of the last pressure to start from
            referenceSpeed      2.4;    // CFL speed floor, m/s (default sqrt(2 g H))
            iteration           projected;  // or monotone
            relaxation          0.5;    // projected 0.5 2D, 0.25 3D; monotone 1
            CFL                 0.4;    // flow CFL; forceFactor...: stepLimits
            c0                  20;     // only with artificial viscosity
        }

SourceFiles
    implicitSolver.C
    implicitSolverTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef implicitSolver_H
#define implicitSolver_H

#include "incompressibleSolver.H"
#include "cappedSolveStop.H"
#include "sphKernelTable.H"
#include "scalarField.H"
#include "vectorField.H"
#include "Enum.H"

namespace Foam
{

class implicitSolver
:
    public incompressibleSolver
{
public:

    //- How a solve's iteration treats a particle that is not compressed
    enum class iterationForm { projected, monotone };
    static const Enum<iterationForm> iterationNames;

private:

    //- Whether it solves for a divergence-free velocity before the
    //  density solve
    const bool divergenceSolve_;

    const scalar tolerance_;
    const scalar divergenceTolerance_;
    const scalar divergenceDensity_;
    const label maxIterations_;
    const iterationForm iteration_;
    const scalar relaxation_;

    //- Share of the last step's pressure a solve starts from
    const scalar warmStart_;

    //- The stop when the density solve keeps reaching its cap
    cappedSolveStop cappedStop_;

    //- Per particle: the factor alpha_i, and work arrays
    scalarField alpha_;
    scalarField dp_;
    vectorField ap_;
    scalarField drhodt_;

    //- Statistics: steps, iterations of each solve, final errors
    label nSteps_;
    label densityIterations_, divergenceIterations_, maxIterationsUsed_;
    scalar lastDensityError_, sumDensityError_, maxDensityError_;
    label capped_;

    //- The solves' pressures, the cloud's carried fields (set by start();
    //  no divergence solve: null)
    scalarField* pDensity_;
    scalarField* pDivergence_;

    //- alpha_i at the cloud's current lists
    void computeFactor();

    //- v += dt a_p(dp)
    void applyPressure(const scalarField& dp, const scalar dt);

    //- One solve: warm start from warmStart of p, then projected Jacobi until
    //  the mean error is within tolerance; returns iterations used
    template<class Error>
    label solve
    (
        const scalar dt,
        const scalar tolerance,
        const label minIterations,
        const Error& error,
        scalarField& p,
        scalar& finalError
    );

public:

    //- A mean error above this (over rho0) is a diverged iteration
    static constexpr scalar divergedError = 1e3;

    //- The iteration of a solve, on any operators: from p (already
    //  applied), until the mean error over rho0 is within tolerance (after
    //  minIterations) or at maxIterations, or once it is not finite or
    //  above divergedError (the caller stops the run). rate(drhodt) gives
    //  Drho/Dt at the current velocities, apply(dp) adds the velocity
    //  change of the pressure dp, error(i, drhodt_i) the predicted error;
    //  relaxation is omega, monotone the iteration form (above); dp and
    //  drhodt are work arrays. Returns the iterations used
    template<class Rate, class Apply, class Error>
    static label projectedJacobi
    (
        const scalarField& alpha,
        const scalar invDt2,
        const scalar rho0,
        const scalar tolerance,
        const label minIterations,
        const label maxIterations,
        const scalar relaxation,
        const bool monotone,
        const Rate& rate,
        const Apply& apply,
        const Error& error,
        scalarField& p,
        scalarField& dp,
        scalarField& drhodt,
        scalar& finalError
    );

    //- The diagonal alpha_i (above) on a state's lists and pair
    //  gradients, walls included if there are any
    static void diagonal
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const bool walls,
        scalarField& alpha
    );

    implicitSolver
    (
        const word& name,
        const bool divergenceSolve,
        const dictionary& dict,
        sphCloud& cloud
    );

    virtual void start();
    virtual void step(const scalar dt);
    virtual void describe(Ostream& os) const;
    virtual void summary(Ostream& os) const;

    //- Mean compression after the last density solve, over rho0
    scalar lastDensityError() const { return lastDensityError_; }
};

} // End namespace Foam

#ifdef NoRepository
    #include "implicitSolverTemplates.C"
#endif

#endif
