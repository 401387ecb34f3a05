/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::targetShapes::sphere

Description
    Solid sphere: f = |p - centre| - radius.

SourceFiles
    sphere.C

\*---------------------------------------------------------------------------*/

#ifndef targetShapes_sphere_H
#define targetShapes_sphere_H

#include "targetShape.H"

namespace Foam
{
namespace targetShapes
{

class sphere
:
    public targetShape
{
    const point centre_;
    const scalar radius_;

public:

    TypeName("sphere");

    explicit sphere(const dictionary& dict);

    virtual scalar f(const point& p) const { return mag(p - centre_) - radius_; }
    virtual std::pair<point, scalar> bounds() const { return {centre_, radius_}; }
    virtual point inside() const { return centre_; }
};

} // End namespace targetShapes
} // End namespace Foam

#endif
