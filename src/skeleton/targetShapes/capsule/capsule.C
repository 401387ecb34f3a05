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

#include "capsule.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace targetShapes
{
    defineTypeNameAndDebug(capsule, 0);
    addToRunTimeSelectionTable(targetShape, capsule, dictionary);
}
}


Foam::targetShapes::capsule::capsule(const dictionary& dict)
:
    p1_(keywords::get<point>(dict, "p1")),
    p2_(keywords::get<point>(dict, "p2")),
    radius_(keywords::getCheck<scalar>(dict, "radius", [](scalar r) { return r > 0; }))
{}


Foam::scalar Foam::targetShapes::capsule::f(const point& p) const
{
    const vector a = p2_ - p1_;
    const scalar t = min(max(((p - p1_) & a)/max(magSqr(a), VSMALL), 0.0), 1.0);
    return mag(p - (p1_ + t*a)) - radius_;
}


// ************************************************************************* //
