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

#include "pathLine.H"
#include "keywords.H"
#include "levelPlanes.H"
#include "CatmullRomSpline.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace skeletonModels
{
    defineTypeNameAndDebug(pathLine, 0);
    addToRunTimeSelectionTable(skeletonModel, pathLine, dictionary);
}
}


Foam::skeletonModels::pathLine::pathLine
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    skeletonModel(dict, surfaceDir),
    points_(keywords::get<pointField>(dict, "points")),
    spline_(keywords::getOrDefault<bool>(dict, "spline", false)),
    K_(levelPlanes::readLevels(dict, max(points_.size(), label(2))))
{
    if (points_.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "points: a path needs at least 2 points, got "
            << points_.size() << exit(FatalIOError);
    }
    for (label i = 1; i < points_.size(); ++i)
    {
        if (mag(points_[i] - points_[i - 1]) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "points " << i - 1 << " and " << i << " coincide at "
                << points_[i] << exit(FatalIOError);
        }
    }
    if (K_ < 2)
    {
        FatalIOErrorInFunction(dict)
            << "levels " << K_ << ": a path needs K >= 2 samples (its ends)"
            << exit(FatalIOError);
    }
    levelPlanes::readDirection(dict);
}


Foam::pointField Foam::skeletonModels::pathLine::curve() const
{
    if (!spline_) return points_;
    const CatmullRomSpline S(points_);
    const label perSegment = 64;
    pointField fine(S.nSegments()*perSegment + 1);
    label n = 0;
    for (label s = 0; s < S.nSegments(); ++s)
    {
        for (label i = 0; i < perSegment; ++i)
        {
            fine[n++] = S.position(s, scalar(i)/perSegment);
        }
    }
    fine[n] = points_.last();
    return fine;
}


Foam::skeleton Foam::skeletonModels::pathLine::extract() const
{
    const vector d = levelPlanes::readDirection(dict_);
    const pointField c = curve();

    // Cumulative arc length along the fine polyline
    scalarList s(c.size(), Zero);
    for (label i = 1; i < c.size(); ++i) s[i] = s[i - 1] + mag(c[i] - c[i - 1]);

    DynamicList<skeleton::node> nodes;
    DynamicList<labelPair> edges;
    label seg = 0;
    for (label k = 0; k < K_; ++k)
    {
        const scalar sk = s.last()*k/(K_ - 1);
        while (seg < c.size() - 2 && s[seg + 1] < sk) ++seg;
        const scalar w = min(max((sk - s[seg])/(s[seg + 1] - s[seg]), 0.0), 1.0);
        skeleton::node nd;
        nd.position = (1 - w)*c[seg] + w*c[seg + 1];
        nd.tangent = (c[seg + 1] - c[seg])/mag(c[seg + 1] - c[seg]);
        nd.level = k;
        nd.height = d & nd.position;
        if (k > 0) edges.append(labelPair(k - 1, k));
        nodes.append(nd);
    }
    return skeleton(typeName, d, std::move(nodes), std::move(edges), nullptr);
}


// ************************************************************************* //
