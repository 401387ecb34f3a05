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

#include "fixed.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace smoothingLengthModels
{
    defineTypeNameAndDebug(fixed, 0);
    addToRunTimeSelectionTable(smoothingLengthModel, fixed, dictionary);
}
}


Foam::smoothingLengthModels::fixed::fixed(const dictionary& dict)
:
    smoothingLengthModel(dict),
    h_(keywords::getOrDefault<scalar>(dict, "h", 0))
{
    if (keywords::found(dict, "h") && !(h_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "h must be positive (or absent: the seeded h), not " << h_
            << exit(FatalIOError);
    }
}


void Foam::smoothingLengthModels::fixed::initialise(sphFluidState& s)
{
    if (h_ > 0) s.h = h_;
}
