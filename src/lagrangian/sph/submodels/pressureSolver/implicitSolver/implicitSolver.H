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
    The incompressible pressure solvers' common part (dfsph, iisph): a
    step of dt starts at a state whose neighbours, density and diagonal
    alpha_i are known:
        [divergence solve on v (dfsph)]; a = non-pressure accelerations
        (gravity, viscosity, control); v* = v + dt a; density solve on v*;
        x += dt v; neighbours, h, density, alpha at the new x.
    Each solve iterates on the pressure p with the diagonal of the
    pressure Poisson equation,
        alpha_i = rho_i^2/(|sum_j m_j gradW_ij + sum_b m_b gradW_ib|^2
                           + sum_j m_i m_j |gradW_ij|^2)
    (DFSPH's factor, whose last sum is sum_j |m_j gradW_ij|^2 for equal
    masses; IISPH's a_ii, Ihmsen et al. 2014, is the same sum once its
    d_ii and d_ji are written out): the predicted error e_i
    (rho_i + dt Drho_i/Dt - rho0, or dt Drho_i/Dt for the divergence)
    changes p_i by omega e_i alpha_i/dt^2, kept p_i >= 0. `iteration
    projected` (default; omega 0.5 in 2D, 0.25 in 3D: on a full lattice
    at h 1.3 dx the largest eigenvalue of alpha A is 2.6 in 2D and 4.2 in
    3D, so Jacobi diverges above omega 0.77 and 0.48; 0.61 and 0.33 at
    1.5 dx, tests/analysis/jacobiBound.py): where p_i > 0 the error counts both
    ways, so too much pressure relaxes; elsewhere only compression.
    `iteration monotone` (omega 1, SPlisHSPlasH's DFSPH): only compression
    counts, so p only grows within a solve: about half the iterations and
    a fifth of the peak compression in a dam break, but a column at rest
    keeps a few per cent too much pressure. Then v += dt a_p(dp)
    with the cloud's pressure pass (the kernels and wall terms WCSPH uses;
    adami2012's wall pressure is extrapolated from dp without the
    body-force term). Applying dp and summing the density rate again is
    IISPH's d_ij expansion of the same product, in two pair passes. A
    solve stops when the mean remaining error over the fluid, over rho0,
    is within the tolerance (after at least 2 density and 1 divergence
    iterations), or at maxIterations. Each solve starts from half its last
    step's pressure (warm start). A particle whose density is below
    divergenceDensity rho0 (a splash or the free surface: its kernel is
    not full) takes no part in the divergence solve, as SPlisHSPlasH
    skips particles with fewer than 20 (3D) or 7 (2D) neighbours, about
    0.6 of a full kernel at its h: its Drho/Dt is not the fluid's
    divergence, and a few neighbours at the edge of its support give it a
    diagonal large enough to blow a velocity-controlled ball apart
    (keyFrame3D). The particles' p is the sum of the
    solves' pressures, the pressure the step applied; the parts are
    carried fields (pDensity, pDivergence), written and read on restart,
    so a restart continues the same run.

        pressureSolver
        {
            type                dfsph;  // or iisph
            tolerance           5e-4;   // mean compression after the density solve
            divergenceTolerance 1e-3;   // dfsph: mean dt Drho/Dt/rho0 after its divergence solve
            divergenceDensity   0.6;    // dfsph: below this rho/rho0, no divergence solve
            maxIterations       100;    // each solve's cap
            iteration           projected; // or monotone
            relaxation          0.5;    // omega; projected 0.5 (2D), 0.25 (3D); monotone 1
            CFL                 0.4;    // flow CFL h/|v|max (forceFactor, viscousFactor as stepLimits)
            c0                  20;     // only with artificial viscosity (its alpha c0 mu term)
        }

    Needs summation density, the monaghan pressure gradient and a
    non-conservative smoothing length (grad-h's Omega terms are not in the
    diagonal): FatalIOError otherwise.

SourceFiles
    implicitSolver.C
    implicitSolverTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef implicitSolver_H
#define implicitSolver_H

#include "pressureSolver.H"
#include "stepLimits.H"
#include "sphKernelTable.H"
#include "scalarField.H"
#include "vectorField.H"
#include "Enum.H"

namespace Foam
{

class implicitSolver
:
    public pressureSolver
{
public:

    //- How a solve's iteration treats a particle that is not compressed
    enum class iterationForm { projected, monotone };
    static const Enum<iterationForm> iterationNames;

private:

    //- The model's name (messages) and whether it solves for a
    //  divergence-free velocity before the density solve
    const word name_;
    const bool divergenceSolve_;

    const stepLimits limits_;
    const scalar tolerance_;
    const scalar divergenceTolerance_;
    const scalar divergenceDensity_;
    const label maxIterations_;
    const iterationForm iteration_;
    const scalar relaxation_;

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

    //- One solve: warm start from half of p, then projected Jacobi until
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
    virtual scalar maxDeltaT() const;
    virtual void step(const scalar dt);
    virtual scalar soundSpeed() const { return 0; }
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
