/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "patchInteractionModel.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(patchInteractionModel, 0);
    defineRunTimeSelectionTable(patchInteractionModel, dictionary);
}


Foam::autoPtr<Foam::patchInteractionModel> Foam::patchInteractionModel::New
(
    const dictionary& cloudDict,
    const polyMesh& mesh
)
{
    keywords::refuseMoved
    (
        cloudDict, "wallRestitution", "patchInteraction { type reflect; restitution e; }"
    );
    const dictionary& dict = keywords::optionalDict(cloudDict, "patchInteraction");
    const word type = keywords::getOrDefault<word>(dict, "type", "reflect");
    return selectModelType<patchInteractionModel>(dict, "patchInteraction", type, mesh);
}
