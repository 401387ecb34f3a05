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
    Foam::targetSurface

Description
    A closed, manifold triangle surface of the case (constant/triSurface,
    STL/OBJ/OFF/PLY) held as a CGAL Surface_mesh, oriented outward, with
    an AABB tree for distances and an inside test. CGAL stays behind the
    pimpl (targetSurfaceCGAL.H) so users of this header compile without it.

    Reading rejects, with a FatalIOError naming the dictionary and keyword:
    a missing or unreadable file, a non-manifold soup, a surface with
    boundary edges (not closed).

SourceFiles
    targetSurface.C

\*---------------------------------------------------------------------------*/

#ifndef targetSurface_H
#define targetSurface_H

#include "fileName.H"
#include "pointField.H"
#include "boundBox.H"
#include "dictionary.H"
#include <memory>

namespace Foam
{

class targetSurface
{
public:

    struct cgal;

private:

    std::unique_ptr<cgal> cgal_;
    fileName file_;

public:

    //- Read file; errors are FatalIOErrors against dict's keyword
    targetSurface(const fileName& file, const dictionary& dict, const word& keyword);

    ~targetSurface();

    const fileName& file() const { return file_; }
    label nTriangles() const;
    label nPoints() const;
    boundBox bounds() const;

    //- Connected surface pieces (two separate spheres: 2)
    label nComponents() const;

    //- Lowest and highest vertex heights d.x
    std::pair<scalar, scalar> heightRange(const vector& d) const;

    //- Enclosed volume
    scalar volume() const;

    //- Strictly inside (on the surface counts as outside)
    bool inside(const point& p) const;

    //- Distance to the surface, negative inside
    scalar signedDistance(const point& p) const;

    //- Nearest point on the surface
    point nearest(const point& p) const;

    //- Closed polylines (last point not repeated) where the plane
    //  n.x = c cuts the surface
    List<pointField> slice(const vector& n, const scalar c) const;

    //- The CGAL mesh and trees, for models (targetSurfaceCGAL.H)
    const cgal& mesh() const { return *cgal_; }
};

} // End namespace Foam

#endif
