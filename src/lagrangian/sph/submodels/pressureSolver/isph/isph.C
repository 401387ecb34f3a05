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

#include "isph.H"
#include "addToRunTimeSelectionTable.H"
#include "keywords.H"
#include "readEnum.H"
#include "sphCloud.H"
#include "boundaryModel.H"
#include "implicitSolver.H"
#include "matrixFreeSolve.H"
#include <chrono>

namespace Foam
{
namespace pressureSolvers
{
    defineTypeNameAndDebug(isph, 0);
    addToRunTimeSelectionTable(pressureSolver, isph, dictionary);
}
}


const Foam::Enum<Foam::pressureSolvers::isph::operatorType>
Foam::pressureSolvers::isph::operatorNames
({
    { operatorType::consistent, "consistent" },
    { operatorType::laplacian, "laplacian" },
});


namespace
{

double secondsSince(const std::chrono::steady_clock::time_point& t0)
{
    return
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
       .count();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pressureSolvers::isph::isph(const dictionary& dict, sphCloud& cloud)
:
    incompressibleSolver(typeName, dict, cloud),
    operator_(readEnum(operatorNames, "operator", dict, operatorType::consistent)),
    freeSurface_(keywords::getOrDefault<scalar>(dict, "freeSurface", 0.75)),
    pressureGradient_
    (
        readEnum
        (
            sphPasses::pressureGradientNames, "pressureGradient", dict,
            operator_ == operatorType::laplacian
          ? sphPasses::pressureGradientForm::difference
          : sphPasses::pressureGradientForm::monaghan
        )
    ),
    tolerance_
    (
        keywords::getOrDefault<scalar>
        (
            dict, "tolerance", operator_ == operatorType::laplacian ? 1e-6 : 1e-3
        )
    ),
    maxIterations_(keywords::getOrDefault<label>(dict, "maxIterations", 1000)),
    densityInvariance_(keywords::getOrDefault<scalar>(dict, "densityInvariance", 1)),
    poisson_
    (
        readEnum
        (
            pressurePoisson::solverNames, "solver", dict,
            pressurePoisson::solverType::BiCGSTAB
        ),
        readEnum
        (
            pressurePoisson::preconditionerNames, "preconditioner", dict,
            pressurePoisson::preconditionerType::diagonal
        ),
        tolerance_,
        maxIterations_
    ),
    cappedStop_(dict, typeName, maxIterations_),
    gauge_(false),
    nSteps_(0),
    iterations_(0),
    maxIterationsUsed_(0),
    capped_(0),
    sumResidual_(0),
    sumSurface_(0),
    assemblySeconds_(0),
    solveSeconds_(0)
{
    if (Pstream::parRun())
    {
        FatalIOErrorInFunction(dict)
            << "type isph runs serial only: its Eigen solve spans one"
            << " processor's particles. In parallel use dfsph or iisph (their"
            << " solves run through the halo), or run isph without -parallel"
            << exit(FatalIOError);
    }
    if (!(tolerance_ > 0 && tolerance_ <= 0.1) || maxIterations_ < 1 || maxIterations_ > 100000)
    {
        FatalIOErrorInFunction(dict)
            << "tolerance " << tolerance_ << " must be in (0, 0.1] (default"
            << " 1e-3, laplacian 1e-6: the relative residual |r|/|b| of the"
            << " Poisson solve) and"
            << " maxIterations " << maxIterations_ << " in [1, 100000] (default"
            << " 1000)" << exit(FatalIOError);
    }
    if (!(freeSurface_ > 0 && freeSurface_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "freeSurface " << freeSurface_ << " must be in (0, 1) (default"
            << " 0.75: a particle whose divergence of position is below"
            << " 0.75 d is on the free surface, p = 0; Lind et al. 2012)"
            << exit(FatalIOError);
    }
    if (!(densityInvariance_ >= 0 && densityInvariance_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "densityInvariance " << densityInvariance_ << " must be in"
            << " [0, 1] (default 1: the source corrects the whole density"
            << " error, Shao & Lo 2003; 0: the velocity divergence alone,"
            << " Cummins & Rudman 1999)" << exit(FatalIOError);
    }
    const boundaryModel& walls = cloud.boundary();
    const bool cg = poisson_.solver() == pressurePoisson::solverType::CG;
    const pressurePoisson::preconditionerType pre = poisson_.preconditioner();
    if (walls.active() && !walls.linearWallPressure())
    {
        FatalIOErrorInFunction(keywords::subDict(cloud.dict(), "boundary"))
            << "type " << walls.type() << ": pressureSolver isph needs walls"
            << " whose pressure is extrapolated from the fluid (valid with"
            << " isph: adami2012, none)" << exit(FatalIOError);
    }
    if (operator_ == operatorType::consistent && (cg || pre != pressurePoisson::preconditionerType::diagonal))
    {
        FatalIOErrorInFunction(dict)
            << "operator consistent is solved matrix-free by BiCGSTAB with"
            << " its exact diagonal: solver and preconditioner belong to"
            << " operator laplacian (valid with consistent: solver BiCGSTAB,"
            << " preconditioner diagonal)" << exit(FatalIOError);
    }
    if (cg && walls.active())
    {
        FatalIOErrorInFunction(dict)
            << "solver CG: the walls' extrapolated pressure makes the matrix"
            << " non-symmetric, which CG cannot solve (valid with walls:"
            << " BiCGSTAB)" << exit(FatalIOError);
    }
    if
    (
        (cg && pre == pressurePoisson::preconditionerType::ILU)
     || (!cg && pre == pressurePoisson::preconditionerType::incompleteCholesky)
    )
    {
        FatalIOErrorInFunction(dict)
            << "preconditioner " << pressurePoisson::preconditionerNames[pre]
            << " does not go with solver "
            << (cg ? "CG" : "BiCGSTAB") << " (valid: diagonal, "
            << (cg ? "incompleteCholesky" : "ILU") << ")" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::pressureSolvers::isph::markDirichlet()
{
    const sphFluidState& s = cloud_.state();
    const label n = s.size();
    pressurePoisson::positionDivergence
    (
        s, cloud_.kernelTable(), cloud_.boundary().active(), cloud_.rho0(), divr_
    );
    const scalar threshold = freeSurface_*s.nDim;
    const scalar rho0 = cloud_.rho0();
    dirichlet_.setSize(n);
    label nSurface = 0;
    forAll(dirichlet_, i)
    {
        // A surface particle pressed into another (p = 0 leaves surface
        // particles nothing to part them) takes part in the solve, unless
        // it is as good as alone (a splash with no surface of its own
        // would leave its block of the matrix singular)
        dirichlet_[i] =
            divr_[i] < threshold
         && (s.rho[i] < rho0 || divr_[i] < 0.5*threshold);
        if (dirichlet_[i]) ++nSurface;
    }
    gauge_ = !nSurface && n;
    if (gauge_)
    {
        // No free surface: the pressure is known up to a constant, fixed
        // where a free surface would be, against g
        const vector& g = cloud_.g();
        // Without gravity: where the last pressure was lowest, so that the
        // new one is near p >= 0 (the symmetric gradient sees little
        // tension)
        label top = 0;
        for (label i = 0; i < n; ++i)
        {
            if
            (
                mag(g) > 0
              ? (s.x[i] & g) < (s.x[top] & g)
              : s.p[i] < s.p[top]
            )
            {
                top = i;
            }
        }
        dirichlet_[top] = true;
    }
    sumSurface_ += scalar(nSurface)/max(n, label(1));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pressureSolvers::isph::start()
{
    cloud_.prepareAccelerations();
    if (cloud_.freshStart())
    {
        // The first step's force limit
        cloud_.accelerations(false);
    }
}


void Foam::pressureSolvers::isph::step(const scalar dt)
{
    sphFluidState& s = cloud_.fluid();
    const scalar rho0 = cloud_.rho0();
    const label n = s.size();
    const bool laplacian = operator_ == operatorType::laplacian;
    ++nSteps_;

    // The intermediate velocity and the compression it would make
    cloud_.accelerations(false);
    cloud_.kick(dt);
    cloud_.densityRate(drhodt_);
    if (laplacian && cloud_.boundary().active())
    {
        // The step's gravity into a wall is the walls' Neumann condition,
        // dp/dn = rho g.n (their extrapolated pressure, in the matrix):
        // the source keeps only the velocity into the wall it started with
        const vector dtg = dt*cloud_.g();
        const sphKernelTable& W = cloud_.kernelTable();
        scalarField gravityRate(n, Zero);
        boundaryModel::addWallSums
        (
            s, gravityRate,
            [&](label, label b, const vector& rib, scalar r, scalar hi, scalar hb)
            {
                return s.mb[b]*W.dWdr(r, hi, hb)/r*(dtg & rib);
            }
        );
        drhodt_ -= gravityRate;
    }
    markDirichlet();

    // The predicted compression; below rho0 a particle is expanded only if
    // its kernel is full (div r near d): with fewer neighbours it is short
    // of them (near a surface or a splash), not fluid to pull together
    source_.setSize(n);
    const scalar full = fullKernel*s.nDim;
    forAll(source_, i)
    {
        const scalar drho = s.rho[i] - rho0;
        source_[i] =
            dt*drhodt_[i]
          + (drho > 0 || divr_[i] >= full ? densityInvariance_*drho : 0);
        // The Laplacian's right-hand side, -div(grad p/rho)
        if (laplacian) source_[i] /= s.rho[i]*dt*dt;
    }
    if (gauge_)
    {
        // Only a source of zero sum has a solution without a free surface
        // (the rows sum to zero): the fluid's net compression would
        // otherwise all go to the gauge particle
        source_ -= average(source_);
    }

    // From the last step's pressure; the surface holds 0
    scalarField p(s.p);
    forAll(dirichlet_, i)
    {
        if (dirichlet_[i]) p[i] = 0;
    }
    auto t0 = std::chrono::steady_clock::now();
    scalar residual = 0;
    const label it = laplacian ? solveLaplacian(p, residual) : solveConsistent(dt, p, residual);
    solveSeconds_ += secondsSince(t0);
    if (!std::isfinite(residual) || !std::isfinite(gSum(p)))
    {
        FatalErrorInFunction
            << "isph: the pressure Poisson solve diverged at t = "
            << cloud_.mesh().time().timeName() << " (iteration " << it
            << ", relative residual " << residual << "); the last written"
            << " time holds the last good state. A smaller CFL keeps it"
            << " bounded" << exit(FatalError);
    }
    iterations_ += it;
    maxIterationsUsed_ = max(maxIterationsUsed_, it);
    if (it >= maxIterations_) ++capped_;
    sumResidual_ += residual;
    cappedStop_.update(it, cloud_.mesh().time());

    // v = v* - dt grad p/rho, the walls' pressure extrapolated as the
    // operator has it (linear; the Laplacian's Neumann condition with g)
    s.p = p;
    s.changed();
    cloud_.correctWalls(nullptr, laplacian ? cloud_.g() : vector::zero, false);
    cloud_.pressureAccelerations(ap_, pressureGradient_);
    forAll(ap_, i) s.U[i] += dt*ap_[i];
    s.changed();

    cloud_.drift(dt);
    cloud_.prepareAccelerations();
    cloud_.shift(dt);
    // s.a holds the non-pressure accelerations of the kick, already in U
    cloud_.finishStep(dt, 0);
}


Foam::label Foam::pressureSolvers::isph::solveLaplacian
(
    scalarField& p,
    scalar& residual
)
{
    const sphFluidState& s = cloud_.state();
    const boundaryModel* walls =
        cloud_.boundary().active() ? &cloud_.boundary() : nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    poisson_.assemble(s, cloud_.kernelTable(), walls, cloud_.g(), dirichlet_, source_, p);
    assemblySeconds_ += secondsSince(t0);
    return poisson_.solve(p, residual);
}


Foam::label Foam::pressureSolvers::isph::solveConsistent
(
    const scalar dt,
    scalarField& p,
    scalar& residual
)
{
    sphFluidState& s = cloud_.fluid();
    const label n = s.size();
    labelList particle(n);
    label nRows = 0;
    forAll(dirichlet_, i)
    {
        if (!dirichlet_[i]) particle[nRows++] = i;
    }
    particle.setSize(nRows);

    // Jacobi preconditioning by the operator's exact diagonal, dt^2/alpha_i
    // (the implicit solvers' factor)
    scalarField alpha;
    implicitSolver::diagonal(s, cloud_.kernelTable(), cloud_.boundary().active(), alpha);
    scalarField invDiag(nRows), b(nRows), x(nRows);
    forAll(particle, r)
    {
        const label i = particle[r];
        invDiag[r] = alpha[i]/(dt*dt);
        b[r] = source_[i];
        x[r] = p[i];
    }

    // A x = minus the density change of the velocity change dt a_p(x): the
    // cloud's own pressure and continuity passes, on a velocity set aside
    const vectorField U(SubField<vector>(s.U, n));
    const auto apply = [&](const scalarField& xr, scalarField& y)
    {
        for (label i = 0; i < n; ++i) s.p[i] = 0;
        forAll(particle, r) s.p[particle[r]] = xr[r];
        s.changed();
        cloud_.correctWalls(nullptr, Zero, false);
        cloud_.pressureAccelerations(ap_, pressureGradient_);
        for (label i = 0; i < n; ++i) s.U[i] = dt*ap_[i];
        s.changed();
        cloud_.densityRate(rate_);
        forAll(particle, r) y[r] = -dt*rate_[particle[r]];
    };
    const label it = matrixFreeSolve(apply, invDiag, b, x, tolerance_, maxIterations_, residual);
    for (label i = 0; i < n; ++i) s.U[i] = U[i];
    s.changed();

    // The Dirichlet entries of p are the step's zeros
    forAll(particle, r) p[particle[r]] = x[r];
    return it;
}


void Foam::pressureSolvers::isph::describe(Ostream& os) const
{
    os  << "    pressureSolver isph: operator " << operatorNames[operator_]
        << ", pressureGradient "
        << sphPasses::pressureGradientNames[pressureGradient_]
        << ", free surface below " << freeSurface_
        << " d of div r, densityInvariance " << densityInvariance_
        << ", serial Eigen solve to tolerance " << tolerance_
        << " or maxIterations " << maxIterations_;
    describeStep(os);
}


void Foam::pressureSolvers::isph::summary(Ostream& os) const
{
    const scalar steps = max(nSteps_, 1);
    os  << "isph: " << nSteps_ << " steps, Poisson iterations per step "
        << iterations_/steps << ", most " << maxIterationsUsed_
        << ", capped in " << capped_ << " solves; mean relative residual "
        << sumResidual_/steps << "; free surface " << 100*sumSurface_/steps
        << " % of the particles; assembly " << assemblySeconds_
        << " s, Eigen solve " << solveSeconds_ << " s" << nl;
}
