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
    Foam::boundaryModels::none

Description
    No boundary particles: walls act only through wallReflection.

\*---------------------------------------------------------------------------*/

#ifndef boundaryModels_none_H
#define boundaryModels_none_H

#include "boundaryModel.H"

namespace Foam
{
namespace boundaryModels
{

class none
:
    public boundaryModel
{
public:

    TypeName("none");

    none(const dictionary& dict, const polyMesh& mesh)
    :
        boundaryModel(dict, mesh)
    {}

    virtual bool active() const { return false; }

    virtual void initialise
    (
        sphFluidState&, const sphKernelTable&, const scalar, const scalar
    )
    {}

    virtual void findNeighbours(sphFluidState&) const {}

    virtual void addAcceleration
    (
        const sphFluidState&, const sphKernelTable&, vectorField&, const bool
    ) const
    {}
};

} // End namespace boundaryModels
} // End namespace Foam

#endif
