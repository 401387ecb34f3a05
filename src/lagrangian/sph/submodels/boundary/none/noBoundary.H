/*---------------------------------------------------------------------------*\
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
        const sphFluidState&, const sphKernelTable&, vectorField&
    ) const
    {}
};

} // End namespace boundaryModels
} // End namespace Foam

#endif
