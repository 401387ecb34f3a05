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

#include "artificial.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(artificial, 0);
    addToRunTimeSelectionTable(viscosityModel, artificial, dictionary);
}
}


Foam::viscosityModels::artificial::artificial(const dictionary& dict)
:
    viscosityModel(dict),
    alpha_(keywords::get<scalar>(dict, "alpha")),
    beta_(keywords::getOrDefault<scalar>(dict, "beta", 0))
{
    if (alpha_ < 0 || beta_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "alpha and beta must be >= 0" << exit(FatalIOError);
    }
}


void Foam::viscosityModels::artificial::addTerm(viscousTerms& terms) const
{
    terms.get<artificialTerm>().alpha += alpha_;
    terms.get<artificialTerm>().beta += beta_;
}


// ************************************************************************* //
