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

#include "cloudFunction.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(cloudFunction, 0);
    defineRunTimeSelectionTable(cloudFunction, dictionary);
}


Foam::autoPtr<Foam::cloudFunction> Foam::cloudFunction::New
(
    const word& name,
    const dictionary& dict,
    const sphCloud& cloud
)
{
    const word type = keywords::getOrDefault<word>(dict, "type", name);
    return selectModelType<cloudFunction>(dict, "cloudFunction", type, cloud);
}
