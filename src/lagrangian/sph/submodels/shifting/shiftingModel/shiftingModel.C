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

#include "shiftingModel.H"
#include "keywords.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(shiftingModel, 0);
    defineRunTimeSelectionTable(shiftingModel, dictionary);
}


Foam::autoPtr<Foam::shiftingModel> Foam::shiftingModel::New
(
    const dictionary& dict
)
{
    // Absent: no shifting (a dictionary without a type is refused by the
    // keyword check, which names the keywords left unread)
    if (keywords::found(dict, "type"))
    {
        return selectModel<shiftingModel>(dict, "shifting");
    }
    dictionary none;
    none.add("type", word("none"));
    return selectModel<shiftingModel>(none, "shifting");
}
