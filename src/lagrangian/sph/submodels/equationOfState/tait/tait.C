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

#include "tait.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(tait, 0);
    addToRunTimeSelectionTable(equationOfState, tait, dictionary);
}
}


Foam::equationsOfState::tait::tait(const dictionary& dict)
:
    equationOfState(dict),
    c0_(keywords::get<scalar>(dict, "c0")),
    gamma_(keywords::getOrDefault<scalar>(dict, "gamma", 7)),
    B_(rho0_*c0_*c0_/max(gamma_, scalar(1)))
{
    // B's division is guarded above: the check below names the bad value
    if (!(c0_ > 0) || !(gamma_ >= 1) || gamma_ > 20)
    {
        FatalIOErrorInFunction(dict)
            << "c0 must be positive and gamma in [1, 20] (7 for water), not"
            << " c0 " << c0_ << ", gamma " << gamma_ << exit(FatalIOError);
    }
}
