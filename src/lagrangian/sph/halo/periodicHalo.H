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
    Foam::periodicHalo

Description
    Periodic images through the mesh's cyclic patches (translational,
    planar): a particle within reach of a cyclic plane is seen, shifted
    by the patch pair's separation, beyond the plane's partner, so the
    fluid there has its full kernel; a particle that crosses a cyclic
    plane re-enters through the partner. Images of images cover edges and
    corners (a box periodic in x and y). The images are the fluid state's
    ghosts (sphFluidState): the SPH loops read them as neighbours and
    update only the particles they stand for.

SourceFiles
    periodicHalo.C

\*---------------------------------------------------------------------------*/

#ifndef periodicHalo_H
#define periodicHalo_H

#include "polyMesh.H"
#include "pointField.H"
#include "labelList.H"

namespace Foam
{

class periodicHalo
{
    //- One side of a cyclic pair: a point on its plane, its outward unit
    //  normal, and the shift from this side to its partner
    struct plane
    {
        word name;
        point c;
        vector n;
        vector d;
    };

    List<plane> planes_;

    //- Signed distance of p past plane P (> 0: outside, through P)
    static scalar past(const plane& P, const point& p) { return (p - P.c) & P.n; }

public:

    //- The cyclic patches of the mesh; FatalError for a rotational or a
    //  curved one
    explicit periodicHalo(const polyMesh& mesh);

    bool active() const { return planes_.size() > 0; }

    //- Number of cyclic planes (both sides of each pair)
    label nPlanes() const { return planes_.size(); }

    //- p moved back inside through the plane it crossed (none: unchanged)
    point wrapped(const point& p) const;

    //- Every point of x wrapped (no cyclic planes: unchanged)
    void wrap(UList<point>& x) const;

    //- Images of x within reach of a cyclic plane, and of those images:
    //  source index and shift of each (image = x[source] + shift)
    void images
    (
        const UList<point>& x,
        const scalar reach,
        labelList& source,
        vectorField& shift
    ) const;

    //- The points of x inside every cyclic plane, then their images
    pointField withImages(const pointField& x, const scalar reach) const;
};

} // End namespace Foam

#endif
