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
    Foam::boundaryModels::akinci2012

Description
    One layer of boundary particles on the wall patches with the volume
    correction of Akinci et al. 2012 (Versatile rigid-fluid coupling):
        psi_b  = rho0 / sum_k W(x_b - x_k)        (k: boundary particles)
        rho_i += sum_b psi_b W_ib
        a_i   -= sum_b psi_b p_i/rho_i^2 grad W_ib
    so unevenly sampled walls still push back evenly. One layer with
    Akinci's psi stands for a whole kernel's worth of fluid (a lattice
    particle by the wall starts far over-dense: src/lagrangian/sph/README.md,
    "Walls"), so psi is scaled to give exactly rho0 to a rest lattice by a
    flat wall (restCalibration, from the kernel) or by `psiFactor`. With
    `slip noSlip` the boundary particles enter the viscous term (psi_b for
    m_b, rho0 for rho_b, the wall's velocity: boundaryParticleModel).

        boundary { type akinci2012; slip freeSlip; }    // or noSlip
        // optional: spacing (default the fluid's), psiFactor (computed)

SourceFiles
    akinci2012.C

\*---------------------------------------------------------------------------*/

#ifndef boundaryModels_akinci2012_H
#define boundaryModels_akinci2012_H

#include "boundaryParticleModel.H"

namespace Foam
{
namespace boundaryModels
{

class akinci2012
:
    public boundaryParticleModel
{
    const scalar psiFactor_;

    //- The particles lie on the wall: they move with it
    virtual void dummyVelocity
    (
        const sphFluidState& s,
        const sphKernelTable&,
        vectorField& Ub
    ) const
    {
        Ub = s.Uw;
    }

public:

    TypeName("akinci2012");

    akinci2012(const dictionary& dict, const polyMesh& mesh);

    //- psi factor giving rest density to a lattice (spacing dx) half a
    //  spacing from a flat wall sampled at spacing dxb
    static scalar restCalibration
    (
        const sphKernelTable& W,
        const scalar dx,
        const scalar dxb,
        const scalar h,
        const label nDim
    );

    virtual void initialise
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const scalar spacing,
        const scalar rho0
    );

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
