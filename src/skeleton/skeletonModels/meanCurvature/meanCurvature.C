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

#include "meanCurvature.H"
#include "levelPlanes.H"
#include "targetSurfaceCGAL.H"
#include "addToRunTimeSelectionTable.H"

#include "sigFpe.H"
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/Random.h>

namespace Foam
{
namespace skeletonModels
{
    defineTypeNameAndDebug(meanCurvature, 0);
    addToRunTimeSelectionTable(skeletonModel, meanCurvature, dictionary);
}
}


Foam::skeletonModels::meanCurvature::meanCurvature
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    skeletonModel(dict, surfaceDir)
{
    readSurface(16);
}


Foam::skeleton Foam::skeletonModels::meanCurvature::extract() const
{
    using Mesh = targetSurface::cgal::Mesh;
    using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;

    const std::shared_ptr<const targetSurface>& surf = surface_;
    const Mesh& mesh = surf->mesh().mesh;
    const levelPlanes L(planes(*surf, 16));
    const vector& d = L.direction();

    Skeletonization::Skeleton skel;
    {
        // CGAL's flat-triangle splitting divides by zero on purpose on
        // fine meshes: OpenFOAM's FPE trap would kill it. A fixed seed
        // makes the result repeatable.
        sigFpe::ignore noTrap;
        CGAL::get_default_random() = CGAL::Random(0);
        CGAL::extract_mean_curvature_flow_skeleton(mesh, skel);
    }

    DynamicList<skeleton::node> nodes;
    for (const auto v : CGAL::make_range(vertices(skel)))
    {
        skeleton::node nd;
        nd.position = targetSurface::cgal::toFoam(skel[v].point);
        nd.height = d & nd.position;
        nd.level = L.slab(nd.height);
        scalar r = 0;
        for (const auto mv : skel[v].vertices)
        {
            r += mag(targetSurface::cgal::toFoam(mesh.point(mv)) - nd.position);
        }
        nd.size = skel[v].vertices.empty() ? 0 : r/skel[v].vertices.size();
        nodes.append(nd);
    }
    DynamicList<labelPair> edges;
    for (const auto e : CGAL::make_range(boost::edges(skel)))
    {
        edges.append(labelPair(label(source(e, skel)), label(target(e, skel))));
    }
    return skeleton(typeName, d, std::move(nodes), std::move(edges), surf);
}


// ************************************************************************* //
