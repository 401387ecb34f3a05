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
    Foam::targetShape

Description
    Analytic solids for targets and tests, run-time selectable (type):
    sphere, capsule, torus, union. Each is an implicit function f (negative
    inside; the distance to the surface for the primitives) with a bounding
    sphere. meshSurface() turns one into a closed manifold triangle surface
    with CGAL's implicit surface mesher; disjoint members of a union are
    meshed apart, so every piece is found.

        type sphere;  centre (0 0 0); radius 0.1;
        type capsule; p1 (0 0 0); p2 (0 0 0.2); radius 0.05;
        type torus;   centre (0 0 0); axis (0 1 0); R 0.1; r 0.03;
        type union;   shapes ( { type sphere; ... } { type capsule; ... } );

SourceFiles
    targetShape.C, meshSurface.C

\*---------------------------------------------------------------------------*/

#ifndef targetShape_H
#define targetShape_H

#include "dictionary.H"
#include "autoPtr.H"
#include "PtrList.H"
#include "pointField.H"
#include "faceList.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class targetShape
{
public:

    TypeName("targetShape");

    declareRunTimeSelectionTable
    (
        autoPtr,
        targetShape,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    targetShape() = default;

    static autoPtr<targetShape> New(const dictionary& dict);

    virtual ~targetShape() = default;

    //- Implicit function, negative inside
    virtual scalar f(const point& p) const = 0;

    //- A sphere (centre, radius) enclosing the solid
    virtual std::pair<point, scalar> bounds() const = 0;

    //- Pieces to mesh separately (a union's disjoint groups); default: this
    virtual UPtrList<const targetShape> pieces() const;

    //- A point strictly inside
    virtual point inside() const = 0;

    //- Closed triangle surface with edges about `size` long: points and
    //  triangles (CGAL make_surface_mesh, Manifold_tag)
    void meshSurface(const scalar size, pointField& points, faceList& faces) const;

    //- Write it as ASCII STL
    void writeSTL(const scalar size, const fileName& file) const;
};

} // End namespace Foam

#endif
