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

#include "sphere.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace targetShapes
{
    defineTypeNameAndDebug(sphere, 0);
    addToRunTimeSelectionTable(targetShape, sphere, dictionary);
}
}


Foam::targetShapes::sphere::sphere(const dictionary& dict)
:
    centre_(keywords::get<point>(dict, "centre")),
    radius_(keywords::getCheck<scalar>(dict, "radius", [](scalar r) { return r > 0; }))
{}


// ************************************************************************* //
