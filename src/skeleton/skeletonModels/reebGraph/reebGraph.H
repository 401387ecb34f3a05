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
    slabs that share a cross-section region. One pass, no re-meshing:
    face pieces per slab joined across shared edges (union-find), pieces
    closing onto one region of a level cut (CGAL Polygon_mesh_slicer) one
    component. Volumes and centroids by the divergence theorem, fields with
    no flux through the level planes (z along d): V = surf (x n_x + y n_y)/2,
    int x = surf x^2/2 n_x, int y = surf y^2/2 n_y, int z = surf x z n_x.
    A node keeps its component's mid-plane contours and the size
    sqrt(V/(pi dz)); `nodePlacement inside` moves one whose centroid is
    outside its piece to its section's deepest point (sectionDepth.H).

        skeleton { type reebGraph; surface shape.stl; levels 16;   // required
                   direction (0 0 1); nodePlacement centroid; }   // defaults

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
