/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "levelCentroids.H"
#include "levelPlanes.H"
#include "targetSurfaceCGAL.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace skeletonModels
{
    defineTypeNameAndDebug(levelCentroids, 0);
    addToRunTimeSelectionTable(skeletonModel, levelCentroids, dictionary);
}
}


Foam::skeletonModels::levelCentroids::levelCentroids
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    skeletonModel(dict, surfaceDir)
{
    readSurface();
}


Foam::skeleton Foam::skeletonModels::levelCentroids::extract() const
{
    const std::shared_ptr<const targetSurface>& surf = surface_;
    const auto& mesh = surf->mesh().mesh;
    const levelPlanes L(planes(*surf));
    const vector& d = L.direction();
    const label K = L.K();

    pointField P(mesh.number_of_vertices());
    for (const auto v : mesh.vertices())
    {
        P[v.idx()] = targetSurface::cgal::toFoam(mesh.point(v));
    }

    List<vector> sum(K, Zero);
    labelList count(K, Zero);
    for (const point& p : P)
    {
        const label k = L.slab(d & p);
        sum[k] += p;
        ++count[k];
    }
    scalarList spread(K, Zero);
    for (const point& p : P)
    {
        const label k = L.slab(d & p);
        const vector r = p - sum[k]/count[k];
        spread[k] += magSqr(r - (r & d)*d);
    }

    DynamicList<skeleton::node> nodes;
    DynamicList<labelPair> edges;
    for (label k = 0; k < K; ++k)
    {
        if (!count[k]) continue;
        skeleton::node nd;
        nd.position = sum[k]/count[k];
        nd.level = k;
        nd.height = d & nd.position;
        nd.size = Foam::sqrt(spread[k]/count[k]);
        nd.contours = surf->slice(d, L.mid(k));
        if (nodes.size()) edges.append(labelPair(nodes.size() - 1, nodes.size()));
        nodes.append(nd);
    }
    return skeleton(typeName, d, std::move(nodes), std::move(edges), surf);
}


// ************************************************************************* //
