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
    Foam::shiftingModels::none

Description
    No shifting (the default): the particles move with the flow alone.

SourceFiles
    noShifting.C

\*---------------------------------------------------------------------------*/

#ifndef shiftingModels_none_H
#define shiftingModels_none_H

#include "shiftingModel.H"

namespace Foam
{
namespace shiftingModels
{

class none
:
    public shiftingModel
{
public:

    TypeName("none");

    explicit none(const dictionary& dict) : shiftingModel(dict) {}

    virtual bool active() const { return false; }

    virtual void shifts
    (
        const sphFluidState& s, const sphKernelTable&, const scalar, const scalar,
        const bool, vectorField& dr
    ) const
    {
        dr.setSize(s.size(), Zero);
    }
};

} // End namespace shiftingModels
} // End namespace Foam

#endif
