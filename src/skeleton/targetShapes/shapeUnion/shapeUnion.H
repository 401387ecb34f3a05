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
    Foam::targetShapes::shapeUnion

Description
    Union of shapes, f = min_i f_i (type union):

        type union; shapes ( { type capsule; ... } { type capsule; ... } );

    Members whose bounding spheres do not touch, directly or through
    others, form separate pieces that are meshed apart (two spheres side by
    side give two closed surfaces in one file).

SourceFiles
    shapeUnion.C

\*---------------------------------------------------------------------------*/

#ifndef targetShapes_shapeUnion_H
#define targetShapes_shapeUnion_H

#include "targetShape.H"

namespace Foam
{
namespace targetShapes
{

class shapeUnion
:
    public targetShape
{
    //- Some members of a union, viewed as one shape
    class group
    :
        public targetShape
    {
        UPtrList<const targetShape> members_;
    public:
        explicit group(const UPtrList<const targetShape>& members) : members_(members) {}
        virtual scalar f(const point& p) const;
        virtual std::pair<point, scalar> bounds() const;
        virtual point inside() const { return members_[0].inside(); }
    };

    PtrList<targetShape> members_;
    PtrList<group> groups_;

public:

    TypeName("union");

    explicit shapeUnion(const dictionary& dict);

    virtual scalar f(const point& p) const { return groups_[0].f(p); }
    virtual std::pair<point, scalar> bounds() const;
    virtual point inside() const { return members_[0].inside(); }
    virtual UPtrList<const targetShape> pieces() const;
};

} // End namespace targetShapes
} // End namespace Foam

#endif
