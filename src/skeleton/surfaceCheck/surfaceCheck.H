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
    The one check that a read targetSurface (already closed, manifold and
    finite) is a solid's boundary that the readers can trust, with CGAL's
    Polygon Mesh Processing:
      - no triangle crosses or touches another triangle of its own shell
        (PMP::self_intersections), and no triangle is degenerate;
      - no two shells (connected pieces) intersect or touch;
      - no shell lies inside another (a cavity, or a piece inside a piece:
        per-shell Side_of_triangle_mesh at one vertex of the other shell,
        where the bounding boxes allow it);
      - with `oneShell`, a single shell.
    Used by sphInit's `surface` regions and skeletonModel's `surface`
    (skeletons, key-frame targets, contour kernel lengths), which all
    accept several disjoint shells.

    Shells are numbered from 0 in the order of their first triangle in the
    file; triangles from 0 in the file's order (after CGAL's repair drops
    repeated or degenerate ones, when it does). Each finding gives a point
    as well.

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
