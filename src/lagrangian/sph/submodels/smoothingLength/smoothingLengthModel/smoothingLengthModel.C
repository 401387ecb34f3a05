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

#include "smoothingLengthModel.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(smoothingLengthModel, 0);
    defineRunTimeSelectionTable(smoothingLengthModel, dictionary);
}


Foam::autoPtr<Foam::smoothingLengthModel> Foam::smoothingLengthModel::New
(
    const dictionary& dict
)
{
    return selectModel<smoothingLengthModel>(dict, "smoothingLength");
}
