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
    Foam::skeleton

Description
    The one result type of every skeleton model: nodes (critical points)
    with their type, level, height, cross-section size, tangent and level
    contours; edges; and the queries the control and kernel-length models
    ask of a target.

    Node types come from the edges: a neighbour is below when its level
    (then its height) is lower. end: at most one neighbour; split: two or
    more above (the shape branches going up); merge: two or more below;
    regular: otherwise. Loops are the graph's cycle rank E - V + C.

    A path-line skeleton has no surface: signedDistance is then the
    (unsigned) distance to the path and inside() is false.

SourceFiles
    skeleton.C

\*---------------------------------------------------------------------------*/

#ifndef skeleton_H
#define skeleton_H

#include "pointField.H"
#include "labelPair.H"
#include "Enum.H"
#include "dictionary.H"
#include "DynamicList.H"
#include <memory>

namespace Foam
{

class targetSurface;

class skeleton
{
public:

    enum class nodeType { end, regular, split, merge };
    static const Enum<nodeType> nodeTypeNames;

    struct node
    {
        point position = Zero;
        nodeType type = nodeType::regular;
        //- Slab or sample index (-1: none)
        label level = -1;
        //- direction & position
        scalar height = 0;
        //- Equivalent radius of the cross-section (0 for a path)
        scalar size = 0;
        //- Path tangent (path-line), zero otherwise
        vector tangent = Zero;
        //- Closed level contours through this node's level (may be empty)
        List<pointField> contours;
    };

private:

    word model_;
    vector direction_;
    List<node> nodes_;
    List<labelPair> edges_;
    std::shared_ptr<const targetSurface> surface_;

    //- Types from the edges (see Description)
    void classify();

public:

    //- Takes over the contents of nodes and edges
    skeleton
    (
        const word& model,
        const vector& direction,
        DynamicList<node>&& nodes,
        DynamicList<labelPair>&& edges,
        const std::shared_ptr<const targetSurface>& surface
    );

    // Access

        const word& model() const { return model_; }
        const vector& direction() const { return direction_; }
        const List<node>& nodes() const { return nodes_; }
        const List<labelPair>& edges() const { return edges_; }
        const std::shared_ptr<const targetSurface>& surface() const { return surface_; }
        label size() const { return nodes_.size(); }

    // Topology

        //- Separate pieces of the graph
        label nComponents() const;

        //- Independent cycles, E - V + C
        label nLoops() const;

        label count(const nodeType t) const;

        //- `nodes critical|all` of a model's dictionary (default given):
        //  true for critical (end, split, merge); a FatalIOError names the
        //  choices. Static, so a bad choice fails before a surface is read
        static bool criticalOnly(const dictionary& dict, const word& defaultChoice);

        //- Indices of the critical nodes, or of all
        labelList selected(const bool criticalOnly) const;

    // Queries

        //- Index of the node nearest to p (-1 if there are none)
        label nearestNode(const point& p) const;

        //- Distance from p along dir, both projected into the plane of
        //  node's contours, to the first crossing of one of them; VGREAT
        //  when the ray meets none (or the node has no contour)
        scalar contourDistance(const label nodei, const point& p, const vector& dir) const;

        //- The seed's contour weight (eq. 4.2; its exact form is lost in the
        //  OCR, so ours): with kernel radius R = kappa h at node i's
        //  position and rho_k the distance to its contour along nDirs
        //  directions evenly round it in the contour plane,
        //      d_k = rho_k - R  (> 0: contour outside the kernel circle),
        //      w_c = 1 + mean(d_k)/R,
        //  so w_c R = mean(rho_k): the kernel radius that fits the contour.
        //  Directions that meet no contour are left out; 1 if none does.
        //  A 2D run (planeNormal: its empty direction) takes the two
        //  directions in its plane only, so w_c R is the half-width there.
        scalar contourWeight
        (
            const label nodei,
            const scalar kernelRadius,
            const label nDirs = 16,
            const vector& planeNormal = Zero
        ) const;

        //- Distance to the target surface, negative inside (see Description)
        scalar signedDistance(const point& p) const;

        bool inside(const point& p) const;

        //- Total length of a node's contours
        scalar contourLength(const label nodei) const;
};

} // End namespace Foam

#endif
