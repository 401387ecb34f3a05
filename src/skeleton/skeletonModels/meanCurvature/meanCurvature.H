/*---------------------------------------------------------------------------*\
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
