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
    Foam::patchInteractionModels::reflect

Description
    patchInteraction `reflect` (the default): no fluid particle crosses a
    wall (wallReflection: the rest of the move mirrored back inside, the
    outward normal velocity reversed times the restitution e).

        patchInteraction { type reflect; restitution 0; }   // e in [0, 1]

SourceFiles
    reflect.C

\*---------------------------------------------------------------------------*/

#ifndef patchInteractionModels_reflect_H
#define patchInteractionModels_reflect_H

#include "patchInteractionModel.H"
#include "wallReflection.H"

namespace Foam
{
namespace patchInteractionModels
{

class reflect
:
    public patchInteractionModel
{
    const wallReflection walls_;

public:

    TypeName("reflect");

    reflect(const dictionary& dict, const polyMesh& mesh);

    virtual bool constrain(const point& xOld, point& xNew, vector& U) const
    {
        return walls_.constrain(xOld, xNew, U);
    }

    virtual label nTriangles() const { return walls_.nTriangles(); }
};

} // End namespace patchInteractionModels
} // End namespace Foam

#endif
