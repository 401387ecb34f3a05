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
    Foam::boundaryModel

Description
    Base class of the wall boundary models, selected by
    `boundary { type <name>; }`. A model may place boundary particles on the
    wall patches and add their contributions to density and acceleration.
    Wall crossing is prevented separately, for every model, by
    wallReflection.

SourceFiles
    boundaryModel.C

\*---------------------------------------------------------------------------*/

#ifndef boundaryModel_H
#define boundaryModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "polyMesh.H"
#include "sphFluidState.H"
#include "sphKernelTable.H"
#include "equationOfState.H"
#include "viscousTerms.H"
#include "periodicHalo.H"
#include <functional>

namespace Foam
{

class boundaryModel
{
protected:

    //- The mesh's cyclic planes: boundary particles near one are imaged
    //  beyond its partner, as the fluid is (none: null)
    const periodicHalo* periodic_ = nullptr;

public:

    TypeName("boundaryModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        boundaryModel,
        dictionary,
        (const dictionary& dict, const polyMesh& mesh),
        (dict, mesh)
    );

    boundaryModel(const dictionary&, const polyMesh&) {}

    static autoPtr<boundaryModel> New
    (
        const dictionary& dict,
        const polyMesh& mesh
    );

    virtual ~boundaryModel() = default;

    //- False for `none`: the cloud then skips every boundary call
    virtual bool active() const { return true; }

    //- Whether the walls hold the fluid by viscosity (slip noSlip)
    virtual bool noSlip() const { return false; }

    //- How many kernel supports from a processor's particles its ghosts
    //  must reach: 2 where the wall particles take their state from the
    //  fluid around them (a wall particle of a particle here reads fluid
    //  one support farther)
    virtual label haloLayers() const { return 1; }

    //- The cyclic planes to image boundary particles through (before
    //  initialise)
    void setPeriodic(const periodicHalo& halo) { periodic_ = &halo; }

    //- Create the boundary particles in s (xb, hb, mb)
    virtual void initialise
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const scalar spacing,
        const scalar rho0
    ) = 0;

    //- Update the boundary particles' own state once the fluid pressure
    //  is known (e.g. pressure extrapolation with body force g; density
    //  from eos, or rest density without one); nothing by default.
    //  clamp: a wall pressure below 0 is held at 0 (false: a solver that
    //  needs it linear in the fluid's)
    virtual void correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const equationOfState* eos,
        const vector& g,
        const bool clamp = true
    ) const
    {}

    //- Whether the wall pressure is linear in the fluid's, p_b = sum_f
    //  w_f p_f + offset (a solver that assembles a pressure Poisson matrix
    //  puts it there); false: the model has no wall pressure of its own
    virtual bool linearWallPressure() const { return false; }

    //- p_b's stencil under body force g: visit(f, w_f) for each fluid
    //  particle f, returns the offset (linearWallPressure models)
    virtual scalar wallPressureStencil
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const label b,
        const vector& g,
        const std::function<void(label, scalar)>& visit
    ) const
    {
        return 0;
    }

    //- Fill s.wallNbr for the current fluid positions
    virtual void findNeighbours(sphFluidState& s) const = 0;

    //- Visit the wall pairs of fluid particle i: visit(b, r_ib, |r_ib|, h_i, h_b)
    template<class Visit>
    static void forWallPairs
    (
        const sphFluidState& s,
        const label i,
        const Visit& visit
    )
    {
        for (label k = s.wallNbr.begin(i); k < s.wallNbr.end(i); ++k)
        {
            const label b = s.wallNbr[k];
            const vector rib = s.x[i] - s.xb[b];
            visit(b, rib, mag(rib), s.h[i], s.hb[b]);
        }
    }

    //- A wall pair's direction r_ib as the pair pass takes its kernel
    //  gradient (a scalar times r_ib): by L_i where a gradient correction
    //  has set s.L
    static vector corrected
    (
        const sphFluidState& s,
        const label i,
        const vector& rib
    )
    {
        return s.L.size() > i ? (s.L[i] & rib) : rib;
    }

    //- out[i] += sum over the wall pairs of i of pair(i, b, r_ib, |r_ib|, h_i, h_b),
    //  in parallel over the fluid particles: every wall sum is one of these
    template<class Type, class Pair>
    static void addWallSums
    (
        const sphFluidState& s,
        UList<Type>& out,
        const Pair& pair
    )
    {
        const label n = s.size();
        #pragma omp parallel for schedule(dynamic, 256)
        for (label i = 0; i < n; ++i)
        {
            Type sum(Zero);
            forWallPairs
            (
                s, i,
                [&](label b, const vector& rib, scalar r, scalar hi, scalar hb)
                {
                    if (r > VSMALL) sum += pair(i, b, rib, r, hi, hb);
                }
            );
            out[i] += sum;
        }
    }

    //- Add sum_b m_b W_ib to the fluid densities (every model with
    //  boundary particles: their mass is s.mb)
    void addDensity
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        scalarField& rho
    ) const;

    //- Add the walls' share of the continuity equation,
    //  sum_b m_b (v_i - v_b) . grad W_ib with resting walls (v_b = 0)
    void addDensityRate
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        scalarField& drhodt
    ) const;

    //- Add the walls' pressure force, in the pair pass's symmetric form
    //  or (difference) its (p_b - p_i)/(rho_i rho_b) form
    virtual void addAcceleration
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        vectorField& a,
        const bool difference = false
    ) const = 0;

    //- Add the walls' viscous force (laminar viscosity, no-slip walls);
    //  nothing by default: free slip
    virtual void addViscousAcceleration
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const viscousTerms& v,
        const scalar rho0,
        vectorField& a
    ) const
    {}
};

} // End namespace Foam

#endif
