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
    Foam::targetShapes::torus

Description
    Solid torus of tube radius r round a circle of radius R (centre, axis):
    f = |(rho - R, z)| - r, rho and z the distances from and along the axis.

SourceFiles
    torus.C

\*---------------------------------------------------------------------------*/

#ifndef targetShapes_torus_H
#define targetShapes_torus_H

#include "targetShape.H"

namespace Foam
{
namespace targetShapes
{

class torus
:
    public targetShape
{
    const point centre_;
    const vector axis_;
    const scalar R_, r_;

public:

    TypeName("torus");

    explicit torus(const dictionary& dict);

    virtual scalar f(const point& p) const;
    virtual std::pair<point, scalar> bounds() const { return {centre_, R_ + r_}; }
    virtual point inside() const;
};

} // End namespace targetShapes
} // End namespace Foam

#endif
