/*---------------------------------------------------------------------------*\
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

namespace Foam
{

class boundaryModel
{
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

    //- Create the boundary particles in s (xb, hb, psib)
    virtual void initialise
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const scalar spacing,
        const scalar rho0
    ) = 0;

    //- Fill s.wallNbr for the current fluid positions
    virtual void findNeighbours(sphFluidState& s) const = 0;

    virtual void addDensity
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        scalarField& rho
    ) const = 0;

    virtual void addAcceleration
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        vectorField& a
    ) const = 0;
};

} // End namespace Foam

#endif
