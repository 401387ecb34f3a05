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

#include "gradientCorrectionModel.H"
#include "keywords.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(gradientCorrectionModel, 0);
    defineRunTimeSelectionTable(gradientCorrectionModel, dictionary);
}


Foam::autoPtr<Foam::gradientCorrectionModel> Foam::gradientCorrectionModel::New
(
    const dictionary& dict
)
{
    // Absent: no correction (a dictionary without a type is refused by
    // the keyword check, which names the keywords left unread)
    if (keywords::found(dict, "type"))
    {
        return selectModel<gradientCorrectionModel>(dict, "gradientCorrection");
    }
    dictionary none;
    none.add("type", word("none"));
    return selectModel<gradientCorrectionModel>(none, "gradientCorrection");
}
