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
    Foam::boundaryParticleModel

Description
    The part every boundary model with boundary particles shares: the
    `spacing` keyword (default: the fluid spacing), placing the particles
    (sorted on their own grid, h = the fluid's largest), a memory estimate
    before they are sampled, finding the fluid's wall neighbours, and the
    slip condition, `slip freeSlip;` (default: at water's viscosity the
    wall's shear layer is far thinner than a particle) or `noSlip`, the
    laminar (Morris) term with each boundary particle,
        a_i += m_b nu (1/rho_i + 1/rho_b) (r_ib . grad W_ib)/(r_ib^2 + 0.01 h^2) (v_i - v_b),
    v_b the model's dummyVelocity (adami2012, Adami, Hu & Adams 2012:
    2 u_w - sum_f v_f W_bf/sum_f W_bf; akinci2012: the wall's own), rho_b
    its density (rho0 where it has none). noSlip needs laminar viscosity.

SourceFiles
    boundaryParticleModel.C

\*---------------------------------------------------------------------------*/

#ifndef boundaryParticleModel_H
#define boundaryParticleModel_H

#include "boundaryModel.H"
#include "cellGrid.H"
#include "Enum.H"

namespace Foam
{

class boundaryParticleModel
:
    public boundaryModel
{
public:

    enum class slipCondition { freeSlip, noSlip };
    static const Enum<slipCondition> slipNames;

protected:

    const polyMesh& mesh_;
    const dictionary dict_;
    const scalar spacing_;
    const slipCondition slip_;
    cellGrid grid_;

    //- The boundary particles' velocities in the viscous term (work array)
    mutable vectorField Ub_;

    //- v_b of each boundary particle for the no-slip viscous term
    virtual void dummyVelocity
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        vectorField& Ub
    ) const = 0;

    //- The boundary spacing: the dictionary's or the fluid's
    scalar spacing(const scalar fluidSpacing) const
    {
        return spacing_ > 0 ? spacing_ : fluidSpacing;
    }

    //- Refuse (FatalIOError) before sampling when particles at spacing dx
    //  filling layers `thickness` thick on each side of the walls (0: one
    //  layer) would not fit in the machine's available memory
    void checkMemory(const scalar dx, const scalar thickness, const label nDim) const;

    //- Store xb in s, sorted by grid cell, with h = max fluid h
    void setParticles(sphFluidState& s, const pointField& xb);

public:

    boundaryParticleModel(const dictionary& dict, const polyMesh& mesh);

    virtual void findNeighbours(sphFluidState& s) const;

    virtual bool noSlip() const { return slip_ == slipCondition::noSlip; }

    //- No-slip extrapolates the fluid's velocity to the wall particles
    virtual label haloLayers() const { return noSlip() ? 2 : 1; }

    virtual void addViscousAcceleration
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const viscousTerms& v,
        const scalar rho0,
        vectorField& a
    ) const;
};

} // End namespace Foam

#endif
