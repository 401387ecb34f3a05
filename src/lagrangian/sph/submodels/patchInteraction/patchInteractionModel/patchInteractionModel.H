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
    Foam::patchInteractionModel

Description
    What a fluid particle does at the mesh's wall patches as it moves
    (OpenFOAM's PatchInteractionModel), `patchInteraction` in the cloud's
    properties:

        patchInteraction { type reflect; restitution 0; }   // the default

    reflect (no particle crosses a wall), none (no test: the boundary
    particles alone keep the fluid in; one that leaves the mesh is lost).

SourceFiles
    patchInteractionModel.C

\*---------------------------------------------------------------------------*/

#ifndef patchInteractionModel_H
#define patchInteractionModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "polyMesh.H"

namespace Foam
{

class patchInteractionModel
{
public:

    TypeName("patchInteractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        patchInteractionModel,
        dictionary,
        (const dictionary& dict, const polyMesh& mesh),
        (dict, mesh)
    );

    patchInteractionModel(const dictionary&, const polyMesh&) {}

    //- The cloud's patchInteraction (type reflect when absent)
    static autoPtr<patchInteractionModel> New
    (
        const dictionary& cloudDict,
        const polyMesh& mesh
    );

    virtual ~patchInteractionModel() = default;

    //- The move xOld -> xNew with velocity U, corrected at the walls;
    //  true if it met one
    virtual bool constrain(const point& xOld, point& xNew, vector& U) const = 0;

    //- Wall triangles tested (the start-up line)
    virtual label nTriangles() const { return 0; }
};

} // End namespace Foam

#endif
