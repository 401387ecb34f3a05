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

#include "equationOfState.H"
#include "keywords.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(equationOfState, 0);
    defineRunTimeSelectionTable(equationOfState, dictionary);
}


Foam::equationOfState::equationOfState(const dictionary& dict)
:
    rho0_(keywords::get<scalar>(dict, "rho0")),
    clampNegative_(keywords::getOrDefault<bool>(dict, "clampNegativePressure", true))
{
    if (rho0_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "rho0 must be positive, not " << rho0_ << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::equationOfState> Foam::equationOfState::New
(
    const dictionary& dict
)
{
    return selectModel<equationOfState>(dict, "equationOfState");
}


void Foam::equationOfState::correct(const scalarField& rho, scalarField& p) const
{
    const label n = rho.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar pi = pressure(rho[i]);
        p[i] = clampNegative_ ? max(pi, scalar(0)) : pi;
    }
}
