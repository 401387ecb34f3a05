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
    Foam::skeletonModels::meanCurvature

Description
    A second opinion: CGAL's mean-curvature-flow skeleton
    (CGAL::extract_mean_curvature_flow_skeleton, Tagliasacchi et al. 2012)
    in the common node/edge form. Node levels are the slabs of eq. 4.1
    (levels K, default 16) for classification and output; a node's size is
    the mean distance to the surface vertices it collapsed from. It has no
    level contours. Much slower than reebGraph (a sequence of sparse solves).

        skeleton { type meanCurvature; surface shape.stl; }

SourceFiles
    meanCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonModels_meanCurvature_H
#define skeletonModels_meanCurvature_H

#include "skeletonModel.H"

namespace Foam
{
namespace skeletonModels
{

class meanCurvature
:
    public skeletonModel
{
public:

    TypeName("meanCurvature");

    meanCurvature(const dictionary& dict, const fileName& surfaceDir);

    virtual skeleton extract() const;
};

} // End namespace skeletonModels
} // End namespace Foam

#endif
