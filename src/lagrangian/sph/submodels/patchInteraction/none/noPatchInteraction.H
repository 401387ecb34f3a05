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
    Foam::patchInteractionModels::none

Description
    patchInteraction `none`: moves are not tested against the walls. For
    a mesh without walls (a periodic box) or where the boundary particles
    alone keep the fluid in; a particle that leaves the mesh is lost (and
    counted at write times).

SourceFiles
    noPatchInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef patchInteractionModels_none_H
#define patchInteractionModels_none_H

#include "patchInteractionModel.H"

namespace Foam
{
namespace patchInteractionModels
{

class none
:
    public patchInteractionModel
{
public:

    TypeName("none");

    none(const dictionary& dict, const polyMesh& mesh)
    :
        patchInteractionModel(dict, mesh)
    {}

    virtual bool constrain(const point&, point&, vector&) const { return false; }
};

} // End namespace patchInteractionModels
} // End namespace Foam

#endif
