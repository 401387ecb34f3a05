/*---------------------------------------------------------------------------*\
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
