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
    dictionary d(dict);
    if (!d.found("type")) d.add("type", word("none"));
    return selectModel<shiftingModel>(d, "shifting");
}
