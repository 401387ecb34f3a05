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
    Foam::surfaceCheck

Description
    The one check, with CGAL's Polygon Mesh Processing, that a read
    targetSurface (already closed, manifold and finite) is a solid's
    boundary the readers can trust: no triangle degenerate or crossing or
    touching another of its shell (PMP::self_intersections); no two shells
    intersecting or touching; no shell inside another (Side_of_triangle_mesh
    at one vertex, where the bounding boxes allow); with `oneShell`, a
    single shell. Used by sphInit's `surface` regions and skeletonModel's
    `surface`, which accept several disjoint shells. Findings name shells
    and triangles from 0 in the file's order (after CGAL's repair drops
    repeated or degenerate ones) and give a point.

SourceFiles
    surfaceCheck.C (the CGAL code)

\*---------------------------------------------------------------------------*/

#ifndef surfaceCheck_H
#define surfaceCheck_H

#include "dictionary.H"
#include <string>

namespace Foam
{

class targetSurface;

class surfaceCheck
{
public:

    //- How many shells the reader takes
    enum shells { oneShell, disjointShells };

    //- What is wrong with surf, and what to do about it ("" when nothing)
    static std::string problem(const targetSurface& surf, const shells allowed);

    //- FatalIOError against dict, naming the file and keyword, when
    //  problem() finds anything
    static void check
    (
        const targetSurface& surf,
        const dictionary& dict,
        const word& keyword,
        const shells allowed
    );
};

} // End namespace Foam

#endif
