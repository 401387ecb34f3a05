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

#include "boundaryParticleModel.H"
#include "keywords.H"
#include "readEnum.H"
#include "wallSampler.H"
#include "machineMemory.H"

const Foam::Enum<Foam::boundaryParticleModel::slipCondition>
Foam::boundaryParticleModel::slipNames
({
    { slipCondition::freeSlip, "freeSlip" },
    { slipCondition::noSlip, "noSlip" },
});



Foam::boundaryParticleModel::boundaryParticleModel
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    boundaryModel(dict, mesh),
    mesh_(mesh),
    dict_(dict),
    spacing_(keywords::getOrDefault<scalar>(dict, "spacing", 0)),
    slip_(readEnum(slipNames, "slip", dict, slipCondition::freeSlip))
{
    if (spacing_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "spacing must be positive (or absent), not " << spacing_
            << exit(FatalIOError);
    }
}


void Foam::boundaryParticleModel::checkMemory
(
    const scalar dx,
    const scalar thickness,
    const label nDim
) const
{
    // Wall area (2D: length in the plane), times the sampled thickness
    scalar area = 0;
    for (const label patchi : wallSampler::wallPatches(mesh_))
    {
        area += sum(mesh_.boundaryMesh()[patchi].magFaceAreas());
    }
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh_.solutionD()[d] < 0) area /= mesh_.bounds().span()[d];
    }
    const double count = area*max(2*thickness, dx)/pow(dx, nDim);
    // A lattice point's hash entry, its position and its wall-neighbour
    // pairs: about 200 bytes
    machineMemory::check
    (
        dict_, count, 200, "boundary particles",
        "the wall layers are " + std::to_string(thickness) + " thick (a"
        " kernel support) at spacing " + std::to_string(dx) + ": check the"
        " fluid's h (smoothingLength) and the boundary spacing"
    );
}


void Foam::boundaryParticleModel::setParticles
(
    sphFluidState& s,
    const pointField& xb
)
{
    const scalar h = gMax(SubList<scalar>(s.h, s.size()));
    grid_.reset(mesh_.bounds(), s.listKappa*h, mesh_.solutionD());
    // Images through cyclic planes: the fluid by a periodic end of a wall
    // sees the wall continue (they lie in the grid's edge cells)
    const pointField all
    (
        periodic_ && periodic_->active()
      ? periodic_->withImages(xb, s.listKappa*h)
      : xb
    );
    s.xb = pointField(all, grid_.sort(all));
    s.hb.setSize(s.xb.size(), h);
    s.Uw.setSize(s.xb.size(), Zero);
}


void Foam::boundaryParticleModel::findNeighbours(sphFluidState& s) const
{
    // Particles behind the walls fall in the grid's edge cells (the grid
    // box is the mesh), which the fluid next to the wall still scans
    grid_.neighbours(s.x, s.h, s.xb, s.hb, s.listKappa, false, s.wallNbr);
}


void Foam::boundaryParticleModel::addViscousAcceleration
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousTerms& v,
    const scalar rho0,
    vectorField& a
) const
{
    if (slip_ != slipCondition::noSlip) return;
    dummyVelocity(s, W, Ub_);
    const bool ownDensity = s.rhob.size() == s.xb.size();
    addWallSums
    (
        s, a,
        [&](label i, label b, const vector& rib, scalar r, scalar hi, scalar hb)
        {
            const scalar rhoB = ownDensity ? s.rhob[b] : rho0;
            return v.wallTerm
            (
                viscousPair
                {
                    rib, r*r, 0.5*(hi + hb), s.U[i] - Ub_[b], W.dWdr(r, hi, hb)/r,
                    s.rho[i], rhoB, 1/s.rho[i], 1/rhoB, s.mb[b], 0, s.nDim
                }
            );
        }
    );
}
