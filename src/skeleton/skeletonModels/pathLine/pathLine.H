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
    Foam::skeletonModels::pathLine

Description
    A user path is its own skeleton (doc/method.md section 2): K nodes at equal
    arc length along it, first and last at its ends, each with the unit
    tangent; consecutive nodes joined. The path is the polyline through
    `points`, or with `spline true` OpenFOAM's Catmull-Rom spline through
    them (sampled 64 times per segment, so arc lengths are those of a fine
    polyline).

        skeleton
        {
            type    pathLine;
            points  ((0 0 0) (0.1 0.05 0) (0.2 0 0));
            spline  true;       // default false
            levels  16;         // K >= 2 samples (default: number of points)
        }

SourceFiles
    pathLine.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonModels_pathLine_H
#define skeletonModels_pathLine_H

#include "skeletonModel.H"

namespace Foam
{
namespace skeletonModels
{

class pathLine
:
    public skeletonModel
{
    pointField points_;
    bool spline_;
    label K_;

public:

    TypeName("pathLine");

    pathLine(const dictionary& dict, const fileName& surfaceDir);

    //- The fine polyline the samples are taken on
    pointField curve() const;

    virtual skeleton extract() const;
};

} // End namespace skeletonModels
} // End namespace Foam

#endif
