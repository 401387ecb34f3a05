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
    Foam::wallReflection

Description
    The guarantee that no fluid particle crosses a wall: each drift segment
    x_old -> x_new is tested against the wall faces near it (the mesh's own
    wall-patch faces, split into triangles round their centres, binned in a
    grid); at a crossing the rest of the move is mirrored back inside and
    the outward normal velocity is reversed times the restitution e.

SourceFiles
    wallReflection.C

\*---------------------------------------------------------------------------*/

#ifndef wallReflection_H
#define wallReflection_H

#include "polyMesh.H"
#include "boundBox.H"
#include "triPointRef.H"

namespace Foam
{

class wallReflection
{
    //- Wall triangles (a, b, c) and their outward unit normals
    List<FixedList<point, 3>> tris_;
    vectorField normals_;

    //- Triangles per grid cell (CSR)
    labelList cellStart_;
    labelList cellTris_;
    boundBox box_;
    FixedList<label, 3> n_;
    scalar cellSize_;

    scalar restitution_;
    scalar eps_;

    label cellOf(const point& p, const direction d) const;

    //- Earliest outward crossing of segment a->b; -1 if none
    label firstHit(const point& a, const point& b, scalar& t) const;

    //- Visit the triangle indices binned in the cell containing p
    template<class Visit>
    void forTrianglesAt(const point& p, const Visit& visit) const;

public:

    wallReflection(const polyMesh& mesh, const scalar restitution);

    label nTriangles() const { return tris_.size(); }

    //- Move from xOld towards xNew; returns true if it hit a wall
    bool constrain(const point& xOld, point& xNew, vector& U) const;
};

} // End namespace Foam

#endif
