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

#include "sphCloud.H"
#include "sphKernel.H"
#include "sphKernelTable.H"
#include "viscosityModel.H"
#include "boundaryModel.H"
#include "shiftingModel.H"
#include "gradientCorrectionModel.H"
#include "smoothingLengthModel.H"
#include "controlModel.H"
#include "patchInteractionModel.H"
#include "cloudFunctionList.H"
#include "keywords.H"
#include "readEnum.H"
#include "wallSampler.H"
#include "machineMemory.H"

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<sphParticle>, 0);
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCloud::sphCloud
(
    const word& cloudName,
    const fvMesh& mesh,
    const vector& g
)
:
    Cloud<sphParticle>(mesh, cloudName, false),
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            cloudName + "Properties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    ),
    g_(g),
    rho0_(restDensity(dict_)),
    soundSpeed_(0),
    fresh_(false),
    wallMesh_(mesh),
    neighbourhood_(mesh, wallMesh_()),
    shifting_(shiftingModel::New(keywords::optionalDict(dict_, "shifting"))),
    gradientCorrection_
    (
        gradientCorrectionModel::New(keywords::optionalDict(dict_, "gradientCorrection"))
    ),
    dampingEndTime_(0),
    dampingTimeScale_(GREAT),
    nLost_(0),
    controlSeconds_(0)
{
    // The walls and their grid are laid out for lists this far past the
    // support (neighbourSkin when given); the pressure solver then sets
    // the lists' own default skin
    defaultNeighbourSkin(sphNeighbourhood::layoutSkin);

    if (keywords::found(dict_, "damping"))
    {
        const dictionary& d = keywords::subDict(dict_, "damping");
        dampingEndTime_ = keywords::get<scalar>(d, "endTime");
        dampingTimeScale_ = keywords::get<scalar>(d, "timeScale");
        if (dampingTimeScale_ <= 0)
        {
            FatalIOErrorInFunction(d)
                << "timeScale must be positive" << exit(FatalIOError);
        }
    }

    // Cloud reads only the positions; the particle fields are ours to read
    sphParticle::readFields(static_cast<Cloud<sphParticle>&>(*this));
    setGeometry();
    readState();

    kernel_ = sphKernel::New(keywords::subDict(dict_, "kernel"), state_.nDim);
    W_.reset
    (
        new sphKernelTable
        (
            *kernel_,
            readEnum(sphKernelTable::symmetrisationNames, "kernelSymmetrisation", dict_,
                sphKernelTable::symmetrisation::meanLength
            )
        )
    );
    viscosity_ = viscosityModel::NewList(keywords::optionalDict(dict_, "viscosity"));
    for (const viscosityModel& model : viscosity_) model.addTerm(viscous_);
    boundary_ = boundaryModel::New(keywords::subDict(dict_, "boundary"), wallMesh_());
    boundary_->setPeriodic(neighbourhood_.periodic());
    if (boundary_->noSlip() && !viscous_.laminar())
    {
        FatalIOErrorInFunction(keywords::subDict(dict_, "boundary"))
            << "slip noSlip: the walls hold the fluid through the laminar"
            << " viscous term, and viscosity has no laminar model (add"
            << " viscosity { laminar { type laminar; nu 1e-6; } } or use"
            << " slip freeSlip)" << exit(FatalIOError);
    }
    smoothingLength_ = smoothingLengthModel::New(keywords::subDict(dict_, "smoothingLength"));
    if (gradientCorrection_->active() && smoothingLength_->conservative())
    {
        FatalIOErrorInFunction(keywords::subDict(dict_, "gradientCorrection"))
            << "type " << gradientCorrection_->type() << " with smoothingLength "
            << smoothingLength_->type() << ": grad-h's conservative form has"
            << " no corrected gradient (valid with gradH: gradientCorrection"
            << " none)" << exit(FatalIOError);
    }
    control_ = controlModel::New(dict_, mesh.time().globalPath()/mesh.time().constant()/"triSurface");
    if (control_->active() && neighbourhood_.periodic().active())
    {
        FatalIOErrorInFunction(dict_)
            << "control " << control_->type() << " with cyclic patches: the"
            << " control sums do not see the fluid's periodic images yet"
            << " (valid with cyclic patches: control none)"
            << exit(FatalIOError);
    }
    if (Pstream::parRun() && control_->active())
    {
        FatalIOErrorInFunction(dict_)
            << "control " << control_->type() << " in a parallel run: the"
            << " control particles are not replicated across processors yet"
            << " (valid with -parallel: control none; run control cases"
            << " serial)" << exit(FatalIOError);
    }
    if (Pstream::parRun() && smoothingLength_->serialOnly())
    {
        FatalIOErrorInFunction(keywords::subDict(dict_, "smoothingLength"))
            << "type " << smoothingLength_->type() << " in a parallel run:"
            << " its contour sums look up the fluid particle nearest to each"
            << " skeleton node, which is not reduced across processors yet"
            << " (valid with -parallel: fixed, adaptiveDensity, gradH)"
            << exit(FatalIOError);
    }
    walls_ = patchInteractionModel::New(dict_, wallMesh_());

    smoothingLength_->initialise(state_);
    if (gMin(state_.h) <= 0)
    {
        FatalIOErrorInFunction(dict_)
            << "particles need a positive smoothing length h: give"
            << " smoothingLength { h ..; } or seed them with sphInit"
            << exit(FatalIOError);
    }

    // Fluid lattice spacing from the particle mass, for the boundary
    const scalar dx =
        kernel_->latticeSpacing
        (
            gAverage(state_.m), rho0_, gAverage(state_.h)
        );
    checkLengths(dx);
    boundary_->initialise(state_, *W_, dx, rho0_);
    // The fluid and the boundary particles as the passes hold them, before
    // the first neighbour lists are built
    machineMemory::check
    (
        dict_, double(state_.size()) + nBoundary(), machineMemory::bytesPerParticle,
        "fluid and boundary particles",
        "run it on a machine with more memory, in parallel, or coarser"
    );

    if (control_->active())
    {
        // A restart takes the control particles' origins from their cloud
        IOField<vector> origins
        (
            IOobject
            (
                cloudName + "ControlOrigins",
                mesh.time().timeName(),
                "uniform",
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE
            ),
            pointField()
        );
        control_->initialise(state_, mesh.time().value(), origins);
        Info<< "    control " << control_->type() << ": "
            << control_->positions().size() << " control particles, "
            << controlModel::interpretationNames[control_->form()]
            << (origins.size() ? " (origins read back)" : "") << endl;
    }

    // Accelerations are part of the state: the solver recomputes them only
    // at a fresh start (a restart reads the ones written, so it continues
    // bit for bit)
    fresh_ = gSumMag(state_.a) == 0;

    Info<< "SPH cloud " << cloudName << ": " << nParticles()
        << " fluid particles, " << nBoundary() << " boundary particles, "
        << walls_->nTriangles() << " wall triangles, " << state_.nDim << "D"
        << nl << "    kernel " << kernel_->type()
        << ", rho0 " << rho0_
        << ", viscosity models " << viscosity_.size()
        << ", boundary " << boundary_->type()
        << ", smoothingLength " << smoothingLength_->type() << endl;
    shifting_->describe(Info);
    gradientCorrection_->describe(Info);

    functions_.reset(new cloudFunctionList(*this));
}


Foam::sphCloud::~sphCloud() = default;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::sphCloud::restDensity(const dictionary& dict)
{
    // One rest density for the fluid; an equation of state may repeat it
    // (today's cases give it only there) but not contradict it
    const dictionary* eos = keywords::findDict(dict, "equationOfState");
    const bool inEos = eos && keywords::found(*eos, "rho0");
    if (!keywords::found(dict, "rho0") && !inEos)
    {
        FatalIOErrorInFunction(dict)
            << "rho0: the fluid's rest density [kg/m^3] is missing: give"
            << " `rho0 1000;` in " << dict.name() << exit(FatalIOError);
    }
    const scalar rho0 =
        keywords::found(dict, "rho0") ? keywords::get<scalar>(dict, "rho0") : keywords::get<scalar>(*eos, "rho0");
    if (!(rho0 > 0))
    {
        FatalIOErrorInFunction(dict)
            << "rho0 " << rho0 << ": the rest density must be positive"
            << exit(FatalIOError);
    }
    if (inEos && keywords::get<scalar>(*eos, "rho0") != rho0)
    {
        FatalIOErrorInFunction(*eos)
            << "rho0 " << keywords::get<scalar>(*eos, "rho0") << " in equationOfState"
            << " contradicts the fluid's rho0 " << rho0 << ": give it once"
            << exit(FatalIOError);
    }
    return rho0;
}


void Foam::sphCloud::checkLengths(const scalar dx) const
{
    // The kernel support must fit in the tank, and the mean h/dx lie where
    // a kernel has neighbours but no runaway cost (sphInit's hByDx range,
    // widened for adapted lengths)
    const scalar hMean = sphNeighbourhood::meanH(state_), hMax = sphNeighbourhood::maxH(state_);
    scalar extent = VGREAT;
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh_.solutionD()[d] > 0) extent = min(extent, neighbourhood_.domain().span()[d]);
    }
    if (sphKernel::kappa*hMax > extent)
    {
        FatalIOErrorInFunction(dict_)
            << "a kernel support kappa h = " << sphKernel::kappa*hMax
            << " is wider than the tank (" << extent << " across): check h"
            << " in smoothingLength or sphInitDict's hByDx" << exit(FatalIOError);
    }
    if (hMean/dx < 0.25 || hMean/dx > 8)
    {
        FatalIOErrorInFunction(dict_)
            << "mean h/dx = " << hMean/dx << " (h " << hMean << ", particle"
            << " spacing " << dx << " from the mass) is out of range [0.25, 8]:"
            << " below it particles have too few neighbours, above it the"
            << " cost grows as (h/dx)^d for no gain. Check h in"
            << " smoothingLength" << exit(FatalIOError);
    }
}


void Foam::sphCloud::setGeometry()
{
    const label nD = mesh_.nSolutionD();
    if (nD != 2 && nD != 3)
    {
        FatalErrorInFunction
            << "SPH runs in 2D or 3D; the mesh has " << nD
            << " solution directions" << exit(FatalError);
    }
    state_.nDim = nD;
    state_.emptyDir = -1;
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh_.solutionD()[d] < 0)
        {
            state_.emptyDir = d;
            state_.midPlane = 0.5*(neighbourhood_.domain().min()[d] + neighbourhood_.domain().max()[d]);
        }
    }
}


void Foam::sphCloud::readState()
{
    const label n = size();
    if (returnReduce(n, sumOp<label>()) == 0)
    {
        FatalErrorInFunction
            << "cloud " << name() << " has no particles at time "
            << mesh_.time().timeName() << ": seed it with sphInit"
            << exit(FatalError);
    }
    state_.setSize(n);
    label i = 0;
    for (const sphParticle& p : *this)
    {
        state_.x[i] = p.position();
        state_.withParticleFields([&](auto&... f)
        {
            p.withFields([&](const auto&... pf) { ((f[i] = pf), ...); });
        });
        if (state_.emptyDir >= 0)
        {
            state_.x[i][state_.emptyDir] = state_.midPlane;
        }
        ++i;
    }
}


void Foam::sphCloud::defaultNeighbourSkin(const scalar skin)
{
    neighbourhood_.setSkin(dict_, skin, state_);
}


Foam::scalar Foam::sphCloud::maxDensityError() const
{
    const scalar rho0 = rho0_;
    // Compression only: a summation density is deficient at a free surface
    // by construction, which says nothing about the solver's accuracy
    scalar e = 0;
    for (label i = 0; i < state_.size(); ++i) e = max(e, state_.rho[i]/rho0 - 1);
    return returnReduce(e, maxOp<scalar>());
}


Foam::scalar Foam::sphCloud::maxSpeed() const
{
    scalar v2 = 0;
    for (label i = 0; i < state_.size(); ++i) v2 = max(v2, magSqr(state_.U[i]));
    return Foam::sqrt(returnReduce(v2, maxOp<scalar>()));
}


Foam::scalar Foam::sphCloud::kineticEnergy() const
{
    scalar ke = 0;
    for (label i = 0; i < state_.size(); ++i) ke += 0.5*state_.m[i]*magSqr(state_.U[i]);
    return returnReduce(ke, sumOp<scalar>());
}
