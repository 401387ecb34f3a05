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

#include "reflect.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    namespace patchInteractionModels
    {
        defineTypeNameAndDebug(reflect, 0);
        addToRunTimeSelectionTable(patchInteractionModel, reflect, dictionary);
    }
}


namespace
{
    Foam::scalar restitution(const Foam::dictionary& dict)
    {
        using namespace Foam;
        const scalar e = keywords::getOrDefault<scalar>(dict, "restitution", 0);
        if (!(e >= 0) || e > 1)
        {
            FatalIOErrorInFunction(dict)
                << "restitution " << e << " is out of range [0, 1]: the share"
                << " of the normal speed a particle keeps when it is reflected"
                << " at a wall (default 0)" << exit(FatalIOError);
        }
        return e;
    }
}


Foam::patchInteractionModels::reflect::reflect
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    patchInteractionModel(dict, mesh),
    walls_(mesh, restitution(dict))
{}
