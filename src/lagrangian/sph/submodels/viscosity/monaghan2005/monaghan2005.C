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

#include "monaghan2005.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(monaghan2005, 0);
    addToRunTimeSelectionTable(viscosityModel, monaghan2005, dictionary);
}
}


Foam::viscosityModels::monaghan2005::monaghan2005(const dictionary& dict)
:
    viscosityModel(dict),
    nu_(keywords::get<scalar>(dict, "nu"))
{
    if (nu_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "nu must be >= 0, not " << nu_ << exit(FatalIOError);
    }
}


void Foam::viscosityModels::monaghan2005::addTerm(viscousTerms& terms) const
{
    terms.get<monaghan2005Term>().nu += nu_;
}


// ************************************************************************* //
