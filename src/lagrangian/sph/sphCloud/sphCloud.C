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
#include "keywords.H"
#include "readEnum.H"
#include "wallSampler.H"
#include "machineMemory.H"

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<sphParticle>, 0);
}

const Foam::Enum<Foam::sphCloud::pressureGradientForm>
Foam::sphCloud::pressureGradientNames
({
    { pressureGradientForm::monaghan, "monaghan" },
    { pressureGradientForm::mueller2003, "mueller2003" },
});


const Foam::Enum<Foam::sphCloud::densityForm>
Foam::sphCloud::densityNames
({
    { densityForm::summation, "summation" },
    { densityForm::continuity, "continuity" },
});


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
    domain_(mesh.bounds()),
    wallMesh_(mesh),
    halo_(wallMesh_()),
    procHalo_(mesh, [this](const point& p) { return findCell(p); }),
    pressureGradient_
    (
        readEnum(pressureGradientNames, "pressureGradient", dict_, pressureGradientForm::monaghan
        )
    ),
    density_
    (
        readEnum(densityNames, "density", dict_, densityForm::summation)
    ),
    densityDiffusion_
    (
        densityDiffusionModel::New
        (
            keywords::optionalDict(dict_, "densityDiffusion"), dict_
        )
    ),
    shifting_(shiftingModel::New(keywords::optionalDict(dict_, "shifting"))),
    neighbourSkin_(0),
    eulerianOutput_(keywords::getOrDefault<bool>(dict_, "eulerianOutput", false)),
    dampingEndTime_(0),
    dampingTimeScale_(GREAT),
    nLost_(0),
    writeWalls_(keywords::getOrDefault<bool>(dict_, "writeWalls", true)),
    nListBuilds_(0),
    controlSeconds_(0)
{
    if (densityDiffusion_->active() && density_ != densityForm::continuity)
    {
        FatalIOErrorInFunction(dict_)
            << "densityDiffusion " << densityDiffusion_->type() << " acts on"
            << " the continuity equation: give density continuity, or"
            << " densityDiffusion { type none; } with density summation"
            << exit(FatalIOError);
    }
    // wcsph's; an implicit solver sets its own
    defaultNeighbourSkin(0.1);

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
    for (const viscosityModel& model : viscosity_) model.addCoeffs(viscous_);
    boundary_ = boundaryModel::New(keywords::subDict(dict_, "boundary"), wallMesh_());
    boundary_->setPeriodic(halo_);
    if (boundary_->noSlip() && !viscous_.laminar())
    {
        FatalIOErrorInFunction(keywords::subDict(dict_, "boundary"))
            << "slip noSlip: the walls hold the fluid through the laminar"
            << " viscous term, and viscosity has no laminar model (add"
            << " viscosity { laminar { type laminar; nu 1e-6; } } or use"
            << " slip freeSlip)" << exit(FatalIOError);
    }
    smoothingLength_ = smoothingLengthModel::New(keywords::subDict(dict_, "smoothingLength"));
    control_ = controlModel::New(dict_, mesh.time().globalPath()/mesh.time().constant()/"triSurface");
    if (control_->active() && halo_.active())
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
    if
    (
        Pstream::parRun()
     && (smoothingLength_->type() == "contour" || smoothingLength_->type() == "contourDensity")
    )
    {
        FatalIOErrorInFunction(keywords::subDict(dict_, "smoothingLength"))
            << "type " << smoothingLength_->type() << " in a parallel run:"
            << " its contour sums look up the fluid particle nearest to each"
            << " skeleton node, which is not reduced across processors yet"
            << " (valid with -parallel: fixed, adaptiveDensity, gradH)"
            << exit(FatalIOError);
    }
    const scalar restitution = keywords::getOrDefault<scalar>(dict_, "wallRestitution", 0);
    if (!(restitution >= 0) || restitution > 1)
    {
        FatalIOErrorInFunction(dict_)
            << "wallRestitution " << restitution << " is out of range [0, 1]:"
            << " the share of the normal speed a particle keeps when it is"
            << " reflected at a wall (default 0)" << exit(FatalIOError);
    }
    walls_.reset(new wallReflection(wallMesh_(), restitution));

    smoothingLength_->initialise(state_);
    if
    (
        smoothingLength_->conservative()
     && (
            density_ != densityForm::summation
         || pressureGradient_ != pressureGradientForm::monaghan
        )
    )
    {
        FatalIOErrorInFunction(dict_)
            << "smoothingLength " << smoothingLength_->type() << " is the"
            << " conservative variable-h form: it needs density summation and"
            << " pressureGradient monaghan" << exit(FatalIOError);
    }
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
}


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
    const scalar hMean = meanH(), hMax = maxH();
    scalar extent = VGREAT;
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh_.solutionD()[d] > 0) extent = min(extent, domain_.span()[d]);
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
            state_.midPlane = 0.5*(domain_.min()[d] + domain_.max()[d]);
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
        state_.U[i] = p.U();
        state_.a[i] = p.a();
        state_.rho[i] = p.rho();
        state_.p[i] = p.p();
        state_.h[i] = p.h();
        state_.m[i] = p.mass();
        state_.id[i] = p.origId();
        if (state_.emptyDir >= 0)
        {
            state_.x[i][state_.emptyDir] = state_.midPlane;
        }
        ++i;
    }
}


void Foam::sphCloud::defaultNeighbourSkin(const scalar skin)
{
    neighbourSkin_ = keywords::getOrDefault<scalar>(dict_, "neighbourSkin", skin);
    if (neighbourSkin_ < 0 || neighbourSkin_ > 1)
    {
        FatalIOErrorInFunction(dict_)
            << "neighbourSkin " << neighbourSkin_ << ": give a fraction of the"
            << " kernel support in [0, 1] (default 0.1 with wcsph, 0 with"
            << " dfsph and iisph)" << exit(FatalIOError);
    }
    state_.listKappa = sphKernel::kappa*(1 + neighbourSkin_);
}


Foam::scalar Foam::sphCloud::meanH() const
{
    const label n = returnReduce(state_.size(), sumOp<label>());
    return returnReduce(sum(SubList<scalar>(state_.h, state_.size())), sumOp<scalar>())/max(n, 1);
}


Foam::scalar Foam::sphCloud::maxH() const
{
    return returnReduce(max(SubList<scalar>(state_.h, state_.size())), maxOp<scalar>());
}


void Foam::sphCloud::updateNeighbours(const bool force)
{
    sphFluidState& s = state_;
    bool valid = !force && s.xListed.size() == s.size() && s.hListed.size() == s.size();
    if (valid)
    {
        // A pair listed within (1 + skin) kappa h_ij0 is still complete
        // while 2 max|dx| + kappa max(h - h0) <= skin kappa min(h0): the
        // pair moved at most 2 max|dx| closer and its support grew at most
        // kappa max(h - h0). Shorter h only shrinks the supports.
        const label n = s.size();
        scalar move2 = 0, grow = 0;
        scalar h0 = s.hb.size() ? min(s.hb) : VGREAT;
        #pragma omp parallel for schedule(static) reduction(max:move2, grow) reduction(min:h0)
        for (label i = 0; i < n; ++i)
        {
            move2 = max(move2, magSqr(s.x[i] - s.xListed[i]));
            grow = max(grow, s.h[i] - s.hListed[i]);
            h0 = min(h0, s.hListed[i]);
        }
        const scalar kappa = sphKernel::kappa;
        valid = 2*Foam::sqrt(move2) + kappa*grow <= neighbourSkin_*kappa*h0;
    }
    // Every processor builds together: the halo's messages are collective
    if (Pstream::parRun()) reduce(valid, andOp<bool>());
    if (valid)
    {
        // The ghosts follow their particles
        s.refreshGhosts();
        return;
    }

    // Particles that crossed a cyclic plane re-enter through its partner;
    // those that left this processor's cells move to their new processor
    s.dropGhosts();
    halo_.wrap(s.x);
    procHalo_.migrate(s);
    const label n = s.size();

    // Cells sized for the mean support: a short kernel scans few cells, a
    // long one as many as it needs (cellGrid)
    grid_.reset(domain_, s.listKappa*meanH(), mesh_.solutionD());
    s.permute(grid_.sort(s.x));
    grid_.pairs(s.x, s.h, s.listKappa, s.fluidNbr);
    if (halo_.active() || procHalo_.active())
    {
        addGhosts();
    }
    if (boundary_->active())
    {
        boundary_->findNeighbours(s);
    }
    // The particles' own (ghosts follow them)
    s.xListed = SubField<point>(s.x, n);
    s.hListed = SubField<scalar>(s.h, n);
    ++nListBuilds_;
}


void Foam::sphCloud::addGhosts()
{
    sphFluidState& s = state_;
    const label n = s.size();
    const scalar reach = s.listKappa*maxH();
    labelList source;
    vectorField shift;
    halo_.images(SubList<point>(s.x, n), reach, source, shift);

    // Other processors' particles within reach of these (a wall model
    // that extrapolates the fluid to its particles reads farther)
    labelListList send;
    labelList recvStart;
    pointField xRecv;
    vectorField shiftRecv;
    if (procHalo_.active())
    {
        procHalo_.refer
        (
            s, source, shift, boundary_->haloLayers()*reach,
            send, recvStart, xRecv, shiftRecv
        );
    }
    const label nLocal = source.size(), ng = nLocal + xRecv.size();
    if (!ng && !procHalo_.active()) return;

    // Ghosts in the cell order of their own grid, so the search streams
    pointField xg(ng);
    forAll(source, k) xg[k] = s.x[source[k]] + shift[k];
    forAll(xRecv, k) xg[nLocal + k] = xRecv[k];
    labelList order;
    const scalar support = s.listKappa*meanH();
    if (ng)
    {
        ghostGrid_.reset(boundBox(xg, false), support, mesh_.solutionD());
        order = ghostGrid_.sort(xg);
    }
    labelList ghostSource(ng), recvSlot(xRecv.size());
    vectorField ghostShift(ng);
    forAll(order, k)
    {
        const label c = order[k];
        ghostSource[k] = c < nLocal ? source[c] : -1;
        ghostShift[k] = c < nLocal ? shift[c] : shiftRecv[c - nLocal];
        if (c >= nLocal) recvSlot[c - nLocal] = k;
    }
    s.halo.set(std::move(send), std::move(recvStart), std::move(recvSlot));
    s.setGhosts(std::move(ghostSource), std::move(ghostShift));
    if (!ng) return;

    // Pairs from each particle to the ghosts, within kappa max(h_i, h_j)
    // like the fluid's own
    neighbourList toGhosts;
    ghostGrid_.neighbours
    (
        pointField(SubList<point>(s.x, n)), scalarField(SubList<scalar>(s.h, n)),
        pointField(SubList<point>(s.x, ng, n)),
        scalarField(SubList<scalar>(s.h, ng, n)),
        s.listKappa, false, toGhosts
    );
    cellGrid::append(s.fluidNbr, toGhosts, n);
}


template<bool Own, bool Derivative>
Foam::tmp<Foam::scalarField> Foam::sphCloud::densitySum
(
    const bool pairGradients,
    const bool walls,
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    const sphFluidState& s = state_;
    const sphKernelTable& W = *W_;
    const label n = s.size();
    if (pairGradients) state_.gradW.setSize(s.fluidNbr.nPairs());
    DynamicList<scalar>& gradW = state_.gradW;
    if (Derivative) dRhodh->setSize(n, Zero);

    tmp<scalarField> trho(new scalarField(s.size(), Zero));
    scalarField& rho = trho.ref();
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        if (select && !select(i)) continue;
        const scalar hi = s.h[i];
        scalar sum = s.m[i]*W.W(0, hi);
        scalar dsum = Derivative ? s.m[i]*W.dWdh(0, hi) : 0;
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const scalar r = mag(s.x[i] - s.x[j]);
            const scalar hj = Own ? hi : s.h[j];
            sum += s.m[j]*W.W(r, hi, hj);
            if (Derivative) dsum += s.m[j]*W.dWdh(r, hi);
            if (pairGradients)
            {
                gradW[k] = r > VSMALL ? W.dWdr(r, hi, hj)/r : 0;
            }
        }
        rho[i] = sum;
        if (Derivative) (*dRhodh)[i] = dsum;
    }
    if (walls && boundary_->active())
    {
        boundary_->addDensity(state_, W, rho);
    }
    return trho;
}


Foam::tmp<Foam::scalarField> Foam::sphCloud::densitySum
(
    const bool pairGradients,
    const bool walls,
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    // Compile-time forms: the plain sum stays as lean as it can be. The
    // conservative form gathers with the particle's own h
    if (smoothingLength_->conservative())
    {
        return
            dRhodh
          ? densitySum<true, true>(pairGradients, walls, select, dRhodh)
          : densitySum<true, false>(pairGradients, walls, select, dRhodh);
    }
    return densitySum<false, false>(pairGradients, walls, select, dRhodh);
}


void Foam::sphCloud::computeDensity()
{
    const bool summation = density_ == densityForm::summation;
    tmp<scalarField> rho = densitySum(true, summation);
    if (summation) state_.rho = rho;
}


Foam::tmp<Foam::scalarField> Foam::sphCloud::summationDensity
(
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    updateNeighbours();
    return densitySum(false, true, select, dRhodh);
}


template
<
    Foam::sphCloud::pressureGradientForm P,
    bool Artificial,
    bool Laminar,
    bool GradH,
    bool Pressure
>
void Foam::sphCloud::addPairAccelerations
(
    const viscousCoeffs& v,
    vectorField& a
) const
{
    const sphFluidState& s = state_;
    const sphKernelTable& W = *W_;
    const label n = s.size();
    const scalar c0 = soundSpeed_;

    // Per-particle factors once rather than a division per pair; grad-h
    // divides p/rho^2 by Omega
    const scalarField invRho(1/s.rho);
    const scalarField pOverRho2
    (
        GradH ? s.p*sqr(invRho)/s.omega : s.p*sqr(invRho)
    );

    // Dynamic: pair counts vary (free surface, walls), blocks of 256 keep
    // the two threads even at negligible scheduling cost
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        const point xi = s.x[i];
        const vector Ui = s.U[i];
        vector ai(Zero);
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector rij = xi - s.x[j];

            // (dW/dr)/r: the pair's symmetrised one; with grad-h W(h_i)'s
            // (stored) and W(h_j)'s in the pressure term, their mean in
            // the viscous terms
            scalar g = s.gradW[k];
            if constexpr (GradH)
            {
                const scalar r = mag(rij);
                const scalar gj = r > VSMALL ? W.dWdr(r, s.h[j])/r : 0;
                if (Pressure) ai -= s.m[j]*(pOverRho2[i]*g + pOverRho2[j]*gj)*rij;
                g = 0.5*(g + gj);
            }

            // Factor of -m_j grad W_ij: pressure (monaghan conserves
            // momentum; mueller2003 is the seed's eq. 2.14 over rho_i)
            scalar f =
                GradH || !Pressure ? 0
              : P == pressureGradientForm::monaghan
              ? pOverRho2[i] + pOverRho2[j]
              : 0.5*(s.p[i] + s.p[j])*invRho[i]*invRho[j];

            if (Artificial || Laminar)
            {
                const scalar r2 = magSqr(rij);
                const scalar hij = 0.5*(s.h[i] + s.h[j]);
                const vector vij = Ui - s.U[j];
                if (Artificial)
                {
                    f += v.Pi(c0, vij & rij, r2, hij, 0.5*(s.rho[i] + s.rho[j]));
                }
                if (Laminar)
                {
                    ai +=
                        s.m[j]
                       *v.laminarFactor(r2, hij, g, invRho[i] + invRho[j])
                       *vij;
                }
            }
            ai -= s.m[j]*f*g*rij;
        }
        a[i] += ai;
    }
}


template<Foam::sphCloud::pressureGradientForm P, bool GradH, bool Pressure>
void Foam::sphCloud::addPairAccelerations
(
    const viscousCoeffs& v,
    vectorField& a
) const
{
    if (v.artificial())
    {
        v.laminar()
      ? addPairAccelerations<P, true, true, GradH, Pressure>(v, a)
      : addPairAccelerations<P, true, false, GradH, Pressure>(v, a);
    }
    else if (v.laminar())
    {
        addPairAccelerations<P, false, true, GradH, Pressure>(v, a);
    }
    else if (Pressure)
    {
        addPairAccelerations<P, false, false, GradH, Pressure>(v, a);
    }
}


template<bool Pressure>
void Foam::sphCloud::addPairAccelerations
(
    const viscousCoeffs& v,
    vectorField& a
) const
{
    if (smoothingLength_->conservative())
    {
        addPairAccelerations<pressureGradientForm::monaghan, true, Pressure>(v, a);
    }
    else if (pressureGradient_ == pressureGradientForm::monaghan)
    {
        addPairAccelerations<pressureGradientForm::monaghan, false, Pressure>(v, a);
    }
    else
    {
        addPairAccelerations<pressureGradientForm::mueller2003, false, Pressure>(v, a);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCloud::estimateDensity(const bool fresh)
{
    updateNeighbours(fresh);
    if
    (
        smoothingLength_->correct
        (
            state_, *W_,
            [this]
            (
                const smoothingLengthModel::selector& select,
                scalarField* dRhodh
            )
            {
                return summationDensity(select, dRhodh);
            }
        )
    )
    {
        // New h: the lists stay if their skin covers its growth
        updateNeighbours();
    }
    computeDensity();
    state_.refreshGhosts();
}


void Foam::sphCloud::resetState()
{
    readState();
    state_.xListed.clear();
    state_.hListed.clear();
    smoothingLength_->initialise(state_);
}


void Foam::sphCloud::resume()
{
    // Neighbours and pair gradients for the first drift
    updateNeighbours();
    computeDensity();
}


void Foam::sphCloud::prepareAccelerations()
{
    if (control_->active())
    {
        timedControl([&]
        {
            control_->move(mesh_.time().value());
            smoothingLength_->setControl(control_->positions(), control_->lengths());
        });
    }
    estimateDensity();
    if (control_->active())
    {
        // The density weight of the control lengths, on the current lists
        timedControl([&]{ control_->adaptLengths(state_, *W_, grid_); });
    }
}


void Foam::sphCloud::correctWalls(const equationOfState* eos, const vector& g)
{
    // The solver has set p (and eos rho) on the particles: their ghosts too
    state_.refreshGhosts();
    if (boundary_->active())
    {
        boundary_->correct(state_, *W_, eos, g);
    }
}


void Foam::sphCloud::accelerations(const bool pressure)
{
    state_.refreshGhosts();
    state_.a = g_;
    if (pressure)
    {
        addPairAccelerations<true>(viscous_, state_.a);
        if (boundary_->active())
        {
            boundary_->addAcceleration(state_, *W_, state_.a);
        }
    }
    else
    {
        addPairAccelerations<false>(viscous_, state_.a);
    }
    if (boundary_->active())
    {
        boundary_->addViscousAcceleration(state_, *W_, viscous_, rho0_, state_.a);
    }
    if
    (
        control_->active()
     && control_->form() == controlModel::interpretation::force
    )
    {
        timedControl([&]{ control_->addAccelerations(state_, *W_, grid_, rho0_); });
    }
    if (control_->active())
    {
        // The shape term acts as a force in either interpretation
        timedControl([&]{ control_->addShapeAccelerations(state_, mesh_.time().value()); });
    }
    if (state_.emptyDir >= 0)
    {
        state_.a.replace(state_.emptyDir, 0);
    }
}


void Foam::sphCloud::pressureAccelerations(vectorField& a)
{
    // The ghosts are as correctWalls left them (the solver's order)
    a.setSize(state_.size());
    a = Zero;
    // No viscous coefficients: the pair pass sums the pressure term alone
    addPairAccelerations<true>(viscousCoeffs(), a);
    if (boundary_->active())
    {
        boundary_->addAcceleration(state_, *W_, a);
    }
    if (state_.emptyDir >= 0)
    {
        a.replace(state_.emptyDir, 0);
    }
}


void Foam::sphCloud::kick(const scalar dt)
{
    const label n = state_.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i) state_.U[i] += dt*state_.a[i];
}


void Foam::sphCloud::densityRate(scalarField& drhodt)
{
    state_.refreshGhosts();
    const sphFluidState& s = state_;
    const label n = s.size();
    drhodt.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            sum += s.m[j]*s.gradW[k]*((s.U[i] - s.U[j]) & (s.x[i] - s.x[j]));
        }
        drhodt[i] = sum;
    }
    if (boundary_->active())
    {
        boundary_->addDensityRate(state_, *W_, drhodt);
    }
}


void Foam::sphCloud::integrateDensity(const scalar dt)
{
    const label n = state_.size();
    scalarField drhodt;
    densityRate(drhodt);
    if (densityDiffusion_->active())
    {
        densityDiffusion_->addRate(state_, g_, drhodt);
    }
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i) state_.rho[i] += dt*drhodt[i];
}


void Foam::sphCloud::drift(const scalar dt)
{
    // Density is a position-like variable: it moves with the half-step
    // velocity on the neighbour lists of the start of the step
    if (density_ == densityForm::continuity)
    {
        integrateDensity(dt);
    }

    const label n = state_.size();
    const wallReflection& walls = *walls_;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point xNew = state_.x[i] + dt*state_.U[i];
        walls.constrain(state_.x[i], xNew, state_.U[i]);
        state_.x[i] = xNew;
    }
}


void Foam::sphCloud::finishStep(const scalar dt, const scalar lastKick)
{
    if
    (
        control_->active()
     && control_->form() == controlModel::interpretation::velocity
    )
    {
        // The step's last prepareAccelerations moved the control to t
        timedControl([&]{ control_->constrainVelocities(state_, *W_, grid_, lastKick, g_); });
        if (state_.emptyDir >= 0) state_.U.replace(state_.emptyDir, 0);
    }

    if (mesh_.time().value() <= dampingEndTime_)
    {
        state_.U *= exp(-dt/dampingTimeScale_);
    }
    if (mesh_.time().writeTime())
    {
        storeParticles();
    }
}


void Foam::sphCloud::shift(const scalar dt)
{
    if (!shifting_->active()) return;
    // On the current lists and pair gradients; a shift that would cross a
    // wall is reflected like a drift
    vectorField dr;
    shifting_->shifts(state_, *W_, dt, rho0_, boundary_->active(), dr);
    vectorField U(state_.U);
    const wallReflection& walls = *walls_;
    const label n = state_.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point xNew = state_.x[i] + dr[i];
        walls.constrain(state_.x[i], xNew, U[i]);
        state_.x[i] = xNew;
    }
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
