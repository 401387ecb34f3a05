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
    Foam::targetShapes::capsule

Description
    Solid capsule (a cylinder with hemispherical caps) round the segment
    p1-p2: f = dist(p, segment) - radius.

SourceFiles
    capsule.C

\*---------------------------------------------------------------------------*/

#ifndef targetShapes_capsule_H
#define targetShapes_capsule_H

#include "targetShape.H"

namespace Foam
{
namespace targetShapes
{

class capsule
:
    public targetShape
{
    const point p1_, p2_;
    const scalar radius_;

public:

    TypeName("capsule");

    explicit capsule(const dictionary& dict);

    virtual scalar f(const point& p) const;
    virtual std::pair<point, scalar> bounds() const
    {
        return {0.5*(p1_ + p2_), 0.5*mag(p2_ - p1_) + radius_};
    }
    virtual point inside() const { return 0.5*(p1_ + p2_); }
};

} // End namespace targetShapes
} // End namespace Foam

#endif
