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
    Foam::skeletonModels::reebGraph

Description
    The seed's full skeleton (Table 4-1): the solid between level planes
    z_k and z_k+1 split into connected components, a node at each
    component's volume centroid, an edge between components of adjacent
    slabs that share a cross-section region.

        skeleton { type reebGraph; surface shape.stl; levels 16; direction (0 0 1); }

    How, in one pass without re-meshing: a face spanning slabs k0..k1 has
    one piece per slab; pieces of neighbouring faces join where their shared
    edge spans the slab (union-find). Pieces that close onto one planar
    region of a level cut (CGAL Polygon_mesh_slicer; regions from contour
    nesting) belong to one solid component, which joins a flat torus's outer
    and inner walls. Volumes and centroids come from the divergence theorem
    with fields that have no flux through the level planes, so the clipped
    faces alone give them exactly:
        V = surf (x n_x + y n_y)/2,  int x = surf x^2/2 n_x,
        int y = surf y^2/2 n_y,      int z = surf x z n_x   (z along d).
    Each node keeps the contours of its component on its slab's mid-plane
    and its size sqrt(V/(pi dz)), the radius of its mean cross-section.

    `nodePlacement centroid|inside` (default centroid, the seed's): with
    inside, a node whose centroid lies outside its own piece (a slab piece
    wrapping round a hole, or spanning two legs) moves to the deepest point of its
    mid-plane cross-section near the centroid (maximising depth minus half
    the distance), so control particles aim at the solid.

SourceFiles
    reebGraph.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonModels_reebGraph_H
#define skeletonModels_reebGraph_H

#include "skeletonModel.H"
#include "Enum.H"

namespace Foam
{
namespace skeletonModels
{

class reebGraph
:
    public skeletonModel
{
public:

    //- Where a node sits: its piece's centroid, or inside the piece
    enum class placement { centroid, inside };
    static const Enum<placement> placementNames;

private:

    placement placement_;

public:

    TypeName("reebGraph");

    reebGraph(const dictionary& dict, const fileName& surfaceDir);

    virtual skeleton extract() const;
};

} // End namespace skeletonModels
} // End namespace Foam

#endif
