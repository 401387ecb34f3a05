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
#include "sphKernelTable.H"
#include "controlModel.H"
#include "cloudFunctionList.H"
#include "tetIndices.H"
#include "Map.H"

void Foam::sphCloud::storeParticles()
{
    clear();
    // The ghosts as the fluid now is (a solver may have set p since), for
    // the mesh fields written with the particles
    state_.syncGhosts();

    // The fluid's fields (no ghosts), so a parallel run can move the
    // particles that left this processor's cells since the last list
    // build to the processor that writes them, leaving the state as it is
    sphFluidState out;
    out.copyFluid(state_);
    // A particle past a cyclic plane (since the last list build) is
    // written where it re-enters
    neighbourhood_.place(out);
    const sphFluidState& s = out;
    const label n = s.size();
    const pointField& x = s.x;

    // Cell, tet and barycentric coordinates of every particle, found in
    // parallel; the lazily built searches and addressing come first
    if (n) neighbourhood_.findCell(x[0]);
    (void)mesh_.cellTree();
    (void)mesh_.tetBasePtIs();
    (void)mesh_.cells();
    labelList celli(n), tetFacei(n, -1), tetPti(n, -1);
    List<barycentric> coords(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        celli[i] = s.cell.size() == n ? s.cell[i] : neighbourhood_.findCell(x[i]);
        if (celli[i] >= 0)
        {
            mesh_.findTetFacePt(celli[i], x[i], tetFacei[i], tetPti[i]);
            if (tetFacei[i] >= 0)
            {
                coords[i] =
                    tetIndices(celli[i], tetFacei[i], tetPti[i])
                   .tet(mesh_).pointToBarycentric(x[i]);
            }
        }
    }

    DynamicList<label> lost, stored(n);
    for (label i = 0; i < n; ++i)
    {
        if (celli[i] < 0)
        {
            lost.append(i);
            continue;
        }
        stored.append(i);
        // A point in no tet of its cell (a warped cell): let OpenFOAM
        // track it there from the cell centre
        sphParticle* p =
            tetFacei[i] >= 0
          ? new sphParticle(mesh_, coords[i], celli[i], tetFacei[i], tetPti[i])
          : new sphParticle(mesh_, x[i], celli[i]);
        s.withParticleFields([&](const auto&... f)
        {
            p->withFields([&](auto&... pf) { ((pf = f[i]), ...); });
        });
        addParticle(p);
    }
    storedCarried_.clear();
    forAllConstIters(s.carried, iter)
    {
        storedCarried_.set(iter.key(), scalarField(iter.val(), stored));
    }
    if (lost.size())
    {
        nLost_ += lost.size();
        WarningInFunction
            << lost.size() << " particles outside the mesh at time "
            << mesh_.time().timeName() << ", first at " << x[lost[0]]
            << ": they are not written" << endl;
    }
}


void Foam::sphCloud::writeFields() const
{
    Cloud<sphParticle>::writeFields();
    writeCarried();
    writeControlOrigins();
    functions_->write();
}


void Foam::sphCloud::writeCarried() const
{
    forAllConstIters(storedCarried_, iter)
    {
        IOField<scalar>
        (
            fieldIOobject(iter.key(), IOobject::NO_READ),
            iter.val()
        ).write(iter.val().size() > 0);
    }
}


Foam::scalarField& Foam::sphCloud::carried(const word& name)
{
    auto iter = state_.carried.find(name);
    if (iter.found()) return iter.val();

    scalarField f(state_.size(), Zero);
    IOobject io(fieldIOobject(name, IOobject::READ_IF_PRESENT));
    if (io.typeHeaderOk<IOField<scalar>>(true))
    {
        // The file's order is the particles' as read; the state may have
        // been sorted since: match by origId
        const IOField<scalar> values(io);
        const IOField<label> ids(fieldIOobject("origId", IOobject::MUST_READ));
        if (values.size() != ids.size())
        {
            FatalErrorInFunction
                << values.objectPath() << ": " << values.size()
                << " values for " << ids.size() << " particles"
                << exit(FatalError);
        }
        Map<scalar> byId(2*ids.size());
        forAll(ids, k) byId.set(ids[k], values[k]);
        forAll(f, i) f[i] = byId.lookup(state_.id[i], 0);
    }
    state_.carried.set(name, f);
    return state_.carried.find(name).val();
}


void Foam::sphCloud::writeControlOrigins() const
{
    if (!control_->active()) return;

    // The starting points (one per first-frame node or path particle, not
    // per track), for a restart: in uniform, apart from the cloud's fields
    IOField<vector> origins
    (
        IOobject
        (
            name() + "ControlOrigins",
            mesh_.time().timeName(),
            "uniform",
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        control_->origins()
    );
    origins.write();
}
