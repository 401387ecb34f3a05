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

#include "linear.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(equationOfState, linear, dictionary);
}
}


Foam::equationsOfState::linear::linear(const dictionary& dict)
:
    equationOfState(dict),
    k_(readK(dict))
{}


Foam::scalar Foam::equationsOfState::linear::readK(const dictionary& dict)
{
    const scalar k =
        keywords::found(dict, "k") ? keywords::get<scalar>(dict, "k") : sqr(keywords::get<scalar>(dict, "c0"));
    if (k <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "stiffness k (or c0) must be positive" << exit(FatalIOError);
    }
    return k;
}
