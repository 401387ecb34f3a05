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

#include "torus.H"
#include "keywords.H"
#include "levelPlanes.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace targetShapes
{
    defineTypeNameAndDebug(torus, 0);
    addToRunTimeSelectionTable(targetShape, torus, dictionary);
}
}


Foam::targetShapes::torus::torus(const dictionary& dict)
:
    centre_(keywords::get<point>(dict, "centre")),
    axis_(normalised(keywords::get<vector>(dict, "axis"))),
    R_(keywords::get<scalar>(dict, "R")),
    r_(keywords::get<scalar>(dict, "r"))
{
    if (!(mag(keywords::get<vector>(dict, "axis")) > 0))
    {
        FatalIOErrorInFunction(dict)
            << "axis " << keywords::get<vector>(dict, "axis") << " has no"
            << " direction: give the torus's axis, e.g. (0 0 1)" << exit(FatalIOError);
    }
    if (r_ <= 0 || R_ <= r_)
    {
        FatalIOErrorInFunction(dict)
            << "need R > r > 0, not R " << R_ << ", r " << r_
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::targetShapes::torus::f(const point& p) const
{
    const vector q = p - centre_;
    const scalar z = q & axis_;
    const scalar rho = mag(q - z*axis_);
    return Foam::sqrt(sqr(rho - R_) + sqr(z)) - r_;
}


Foam::point Foam::targetShapes::torus::inside() const
{
    // A point on the core circle
    return centre_ + R_*levelPlanes::perpendicular(axis_);
}


// ************************************************************************* //
