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

#include "implicitSolver.H"
#include "keywords.H"
#include "readEnum.H"
#include "sphCloud.H"
#include "boundaryModel.H"
#include "sphKernelTable.H"



const Foam::Enum<Foam::implicitSolver::iterationForm>
Foam::implicitSolver::iterationNames
({
    { iterationForm::projected, "projected" },
    { iterationForm::monotone, "monotone" },
});



// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::implicitSolver::implicitSolver
(
    const word& name,
    const bool divergenceSolve,
    const dictionary& dict,
    sphCloud& cloud
)
:
    incompressibleSolver(name, dict, cloud),
    divergenceSolve_(divergenceSolve),
    tolerance_(keywords::getOrDefault<scalar>(dict, "tolerance", 5e-4)),
    divergenceTolerance_(keywords::getOrDefault<scalar>(dict, "divergenceTolerance", 1e-3)),
    divergenceDensity_(keywords::getOrDefault<scalar>(dict, "divergenceDensity", 0.6)),
    maxIterations_(keywords::getOrDefault<label>(dict, "maxIterations", 100)),
    iteration_(readEnum(iterationNames, "iteration", dict, iterationForm::projected)),
    relaxation_
    (
        keywords::getOrDefault<scalar>
        (
            dict, "relaxation",
            iteration_ == iterationForm::monotone ? 1
          : cloud.state().nDim == 3 ? 0.25 : 0.5
        )
    ),
    warmStart_(keywords::getOrDefault<scalar>(dict, "warmStart", 0.5)),
    cappedStop_(dict, name, maxIterations_),
    nSteps_(0),
    densityIterations_(0),
    divergenceIterations_(0),
    maxIterationsUsed_(0),
    lastDensityError_(0),
    sumDensityError_(0),
    maxDensityError_(0),
    capped_(0),
    pDensity_(nullptr),
    pDivergence_(nullptr)
{
    if
    (
        !(tolerance_ > 0) || !(divergenceTolerance_ > 0) || maxIterations_ < 2
     || tolerance_ > 0.1 || divergenceTolerance_ > 0.1 || maxIterations_ > 100000
    )
    {
        FatalIOErrorInFunction(dict)
            << "tolerance " << tolerance_ << " and divergenceTolerance "
            << divergenceTolerance_ << " must be in (0, 0.1] (defaults 5e-4,"
            << " 1e-3: mean compression, mean dt Drho/Dt over rho0) and"
            << " maxIterations " << maxIterations_ << " in [2, 100000]"
            << " (default 100)" << exit(FatalIOError);
    }
    if (!(relaxation_ > 0 && relaxation_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "relaxation " << relaxation_ << " must be in (0, 1] (default"
            << " 1 for iteration monotone; for projected 0.5 in 2D, 0.25 in"
            << " 3D: Jacobi on a full lattice at h 1.3 dx (1.5 dx) diverges above"
            << " 0.77 (0.61) in 2D and 0.48 (0.33) in 3D, tests/analysis/jacobiBound.py)"
            << exit(FatalIOError);
    }
    if (!(warmStart_ >= 0 && warmStart_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "warmStart " << warmStart_ << " must be in [0, 1] (default 0.5:"
            << " the share of the last step's pressure a solve starts from)"
            << exit(FatalIOError);
    }
    if (!(divergenceDensity_ >= 0 && divergenceDensity_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "divergenceDensity " << divergenceDensity_ << " must be in [0, 1)"
            << " (default 0.6: particles below 0.6 rho0 take no part in the"
            << " divergence solve; 0: all do)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::implicitSolver::diagonal
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const bool walls,
    scalarField& alpha
)
{
    const label n = s.size();
    alpha.setSize(n);
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        // A pressure on i alone moves i by its own gradient sum and each
        // neighbour j back by m_i gradW_ij: both change rho_i
        vector sumGrad(Zero);
        scalar sumSq = 0;
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector g = s.gradW[k]*(s.x[i] - s.x[j]);
            sumGrad += s.m[j]*g;
            sumSq += s.m[i]*s.m[j]*magSqr(g);
        }
        if (walls)
        {
            // Walls rest: they enter the particle's own velocity change only
            boundaryModel::forWallPairs
            (
                s, i,
                [&](label b, const vector& rib, scalar r, scalar hi, scalar hb)
                {
                    if (r > VSMALL) sumGrad += s.mb[b]*W.dWdr(r, hi, hb)/r*rib;
                }
            );
        }
        const scalar denom = magSqr(sumGrad) + sumSq;
        alpha[i] = denom > VSMALL ? sqr(s.rho[i])/denom : 0;
    }
}


void Foam::implicitSolver::computeFactor()
{
    diagonal
    (
        cloud_.state(), cloud_.kernelTable(), cloud_.boundary().active(),
        alpha_
    );
}


void Foam::implicitSolver::applyPressure
(
    const scalarField& dp,
    const scalar dt
)
{
    sphFluidState& s = cloud_.fluid();
    s.p = dp;
    s.changed();
    cloud_.correctWalls(nullptr, Zero);
    cloud_.pressureAccelerations(ap_);
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i) s.U[i] += dt*ap_[i];
    s.changed();
}


template<class Error>
Foam::label Foam::implicitSolver::solve
(
    const scalar dt,
    const scalar tolerance,
    const label minIterations,
    const Error& error,
    scalarField& p,
    scalar& finalError
)
{
    const scalar invDt2 = 1/(dt*dt);
    const scalar rho0 = cloud_.rho0();

    // Warm start: half the last step's pressure. Measured on the
    // hydrostatic column: all of it leaves the column bouncing (KE
    // 0.005-0.13 J at rest, profile 31-57 % off at tolerance 5e-4), half
    // settles it (1e-5-1e-4 J, 1.3 %): the solve rebuilds it every step
    p *= warmStart_;
    if (gMax(p) > 0) applyPressure(p, dt);

    const label it = projectedJacobi
    (
        alpha_, invDt2, rho0, tolerance, minIterations, maxIterations_,
        relaxation_, iteration_ == iterationForm::monotone,
        [&](scalarField& rate) { cloud_.densityRate(rate); },
        [&](const scalarField& dp) { applyPressure(dp, dt); },
        error, p, dp_, drhodt_, finalError
    );
    if (!std::isfinite(finalError) || finalError > divergedError)
    {
        // Stopped before non-finite velocities reach the drift
        FatalErrorInFunction
            << name_ << ": the pressure iteration diverged at t = "
            << cloud_.mesh().time().timeName() << " (iteration " << it
            << ", mean error " << finalError << "); the last written"
            << " time holds the last good state. A smaller CFL or"
            << " maxDeltaT, or h nearer 1.3 dx (the stability study:"
            << " tutorials/kernelLength/stability), keeps it bounded"
            << exit(FatalError);
    }
    if (it >= maxIterations_) ++capped_;
    maxIterationsUsed_ = max(maxIterationsUsed_, it);
    return it;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::implicitSolver::start()
{
    // Before any sort: a restart reads them from the start time. The
    // cloud keeps them (and permutes them in place) for the whole run
    pDensity_ = &cloud_.carried("pDensity");
    if (divergenceSolve_) pDivergence_ = &cloud_.carried("pDivergence");
    cloud_.prepareAccelerations();
    computeFactor();
    if (cloud_.freshStart())
    {
        // The first step's force limit
        cloud_.accelerations(false);
    }
}


void Foam::implicitSolver::step(const scalar dt)
{
    sphFluidState& s = cloud_.fluid();
    const scalar rho0 = cloud_.rho0();
    ++nSteps_;

    // The velocity divergence-free at the state the last step left
    if (pDivergence_)
    {
        // Deficient particles: no error, and no pressure to warm-start from
        const scalar rhoMin = divergenceDensity_*rho0;
        scalarField& pv = *pDivergence_;
        forAll(pv, i)
        {
            if (s.rho[i] < rhoMin) pv[i] = 0;
        }
        scalar divergenceError = 0;
        divergenceIterations_ += solve
        (
            dt, divergenceTolerance_, 1,
            [&](label i, scalar drhodt)
            {
                return s.rho[i] < rhoMin ? 0 : dt*drhodt;
            },
            pv, divergenceError
        );
    }

    // Predict with the non-pressure accelerations, then make the predicted
    // density the rest density
    cloud_.accelerations(false);
    cloud_.kick(dt);
    const label it = solve
    (
        dt, tolerance_, 2,
        [&](label i, scalar drhodt)
        {
            return s.rho[i] + dt*drhodt - rho0;
        },
        *pDensity_, lastDensityError_
    );
    densityIterations_ += it;
    cappedStop_.update(it, cloud_.mesh().time());
    sumDensityError_ += lastDensityError_;
    maxDensityError_ = max(maxDensityError_, lastDensityError_);

    cloud_.drift(dt);
    cloud_.prepareAccelerations();
    computeFactor();
    s.p = *pDensity_;
    if (pDivergence_) s.p += *pDivergence_;
    s.changed();
    // Shifted on the step's fresh lists; the next solves start from the
    // density and factors before the shift. Summing them again at the
    // shifted positions was tried: it costs a density pass and the
    // Taylor-Green decay rate at 50^2 went from -2.1 % to +67 % off (the
    // solves then work against the shift)
    cloud_.shift(dt);
    // s.a holds the non-pressure accelerations of the kick, already in U
    cloud_.finishStep(dt, 0);
}


void Foam::implicitSolver::describe(Ostream& os) const
{
    os  << "    pressureSolver " << name_ << ": tolerance " << tolerance_;
    if (divergenceSolve_)
    {
        os  << ", divergenceTolerance " << divergenceTolerance_;
    }
    os  << ", maxIterations " << maxIterations_
        << ", iteration " << iterationNames[iteration_]
        << ", relaxation " << relaxation_;
    describeStep(os);
}


void Foam::implicitSolver::summary(Ostream& os) const
{
    const scalar steps = max(nSteps_, 1);
    os  << name_ << ": " << nSteps_ << " steps, iterations per step "
        << densityIterations_/steps << " (density) + "
        << divergenceIterations_/steps << " (divergence), most "
        << maxIterationsUsed_ << ", capped in " << capped_
        << " solves; mean compression after the density solve: mean "
        << sumDensityError_/steps << ", worst " << maxDensityError_
        << ", last " << lastDensityError_ << nl;
}
