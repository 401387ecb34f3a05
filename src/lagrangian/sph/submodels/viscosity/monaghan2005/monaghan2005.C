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
    kinematicViscosity(dict)
{}


void Foam::viscosityModels::monaghan2005::addTerm(viscousTerms& terms) const
{
    addNu<monaghan2005Term>(terms);
}


// ************************************************************************* //
