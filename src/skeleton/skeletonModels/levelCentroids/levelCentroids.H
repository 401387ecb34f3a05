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
    Foam::skeletonModels::levelCentroids

Description
    The seed's simplified skeleton (Table 4-2): each vertex gets the level
        k = floor((z - z_min)/(z_max - z_min) K), clamped to K - 1,
    and each non-empty level one node at the centroid of its vertices,
    chained level to level. Cheap but blind to branches: two arms at one
    height become one node between them. Each node keeps every contour of
    its level's mid-plane and, as size, the RMS in-plane distance of the
    level's vertices from the centroid.

        skeleton { type levelCentroids; surface shape.stl; levels 16; }

SourceFiles
    levelCentroids.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonModels_levelCentroids_H
#define skeletonModels_levelCentroids_H

#include "skeletonModel.H"

namespace Foam
{
namespace skeletonModels
{

class levelCentroids
:
    public skeletonModel
{
public:

    TypeName("levelCentroids");

    levelCentroids(const dictionary& dict, const fileName& surfaceDir);

    virtual skeleton extract() const;
};

} // End namespace skeletonModels
} // End namespace Foam

#endif
