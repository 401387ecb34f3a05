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
    Foam::shiftingModel

Description
    Base class of particle shifting: after each step the fluid particles
    are moved a little down the gradient of their own concentration, so
    they stay evenly spread where the flow would line them up or cluster
    them (the stagnation lines of a vortex), which otherwise costs an SPH
    scheme its accuracy. Selected by

        shifting { type none|lind2012; }

    (default none: the particles move with the flow alone).

SourceFiles
    shiftingModel.C

\*---------------------------------------------------------------------------*/

#ifndef shiftingModel_H
#define shiftingModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "sphFluidState.H"
#include "sphKernelTable.H"

namespace Foam
{

class shiftingModel
{
public:

    TypeName("shiftingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        shiftingModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit shiftingModel(const dictionary&) {}

    //- `type none` when the dictionary is empty or absent
    static autoPtr<shiftingModel> New(const dictionary& dict);

    virtual ~shiftingModel() = default;

    //- False for `none`
    virtual bool active() const { return true; }

    //- Each fluid particle's shift dr for a step dt, on the current
    //  neighbour lists and pair gradients (with walls: their particles
    //  count as fluid at rest density rho0); the cloud moves them
    virtual void shifts
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const scalar dt,
        const scalar rho0,
        const bool walls,
        vectorField& dr
    ) const = 0;

    virtual void describe(Ostream& os) const {}
};

} // End namespace Foam

#endif
