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
    Foam::boundaryModels::adami2012

Description
    Dummy-particle walls of Adami, Hu & Adams 2012 (A generalized wall
    boundary condition for SPH): layers of particles on the fluid lattice
    behind the wall patches, as thick as the kernel support, corners
    filled. Each step their pressure is extrapolated from the fluid,
        p_b = (sum_f p_f W_bf + g . sum_f rho_f (x_b - x_f) W_bf) / sum_f W_bf,
    their density follows from the equation of state, and they enter the
    density sum with the fluid's lattice mass and the pressure force in
    the cloud's symmetric form. Exact hydrostatics at walls. With `slip
    noSlip` the dummy particles carry 2 u_w - sum_f v_f W_bf/sum_f W_bf
    into the viscous term (their eq. 22-23: the fluid's velocity mirrored
    about the wall's).

    Dictionary: spacing (default: the fluid spacing), slip (default
    freeSlip; boundaryParticleModel).

SourceFiles
    adami2012.C

\*---------------------------------------------------------------------------*/

#ifndef boundaryModels_adami2012_H
#define boundaryModels_adami2012_H

#include "boundaryParticleModel.H"

namespace Foam
{
namespace boundaryModels
{

class adami2012
:
    public boundaryParticleModel
{

    //- Fluid neighbours of each boundary particle (the transposed wallNbr)
    mutable labelList bStart_;
    mutable labelList bFluid_;

    //- Shepard extrapolation to boundary particle b: add(f, w, r_bf) for
    //  each fluid neighbour f with its kernel weight w; returns sum w
    template<class Add>
    scalar sumFluid
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const label b,
        const Add& add
    ) const
    {
        scalar sumW = 0;
        for (label k = bStart_[b]; k < bStart_[b + 1]; ++k)
        {
            const label f = bFluid_[k];
            const vector r = s.xb[b] - s.x[f];
            const scalar w = W.W(mag(r), s.h[f], s.hb[b]);
            sumW += w;
            add(f, w, r);
        }
        return sumW;
    }

    virtual void dummyVelocity
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        vectorField& Ub
    ) const;

public:

    TypeName("adami2012");

    adami2012(const dictionary& dict, const polyMesh& mesh);

    //- The wall pressure is extrapolated from the fluid around each
    //  wall particle
    virtual label haloLayers() const { return 2; }

    virtual void initialise
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const scalar spacing,
        const scalar rho0
    );

    virtual void findNeighbours(sphFluidState& s) const;

    virtual void correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const equationOfState* eos,
        const vector& g,
        const bool clamp = true
    ) const;

    virtual bool linearWallPressure() const { return true; }

    //- correct()'s extrapolation before its clamp at 0
    virtual scalar wallPressureStencil
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const label b,
        const vector& g,
        const std::function<void(label, scalar)>& visit
    ) const;

    virtual void addAcceleration
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        vectorField& a,
        const bool difference = false
    ) const;
};

} // End namespace boundaryModels
} // End namespace Foam

#endif
