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
    Foam::skeletonSequence

Description
    A time-dependent target: key-frame surfaces with times, each with its
    own skeleton, so control can move between frames. The model settings
    are shared and a frame may override any of them:

        target
        {
            type    reebGraph;
            levels  16;
            frames
            (
                { time 0;   surface sphere.stl; }
                { time 1.5; surface torus.stl; levels 24; }
            );
        }

    Times must increase strictly.

SourceFiles
    skeletonSequence.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonSequence_H
#define skeletonSequence_H

#include "skeleton.H"
#include "PtrList.H"
#include "dictionary.H"
#include "Tuple2.H"

namespace Foam
{

class skeletonSequence
{
    scalarList times_;
    PtrList<skeleton> frames_;

public:

    skeletonSequence(const dictionary& dict, const fileName& surfaceDir);

    label size() const { return frames_.size(); }
    scalar time(const label i) const { return times_[i]; }
    const skeleton& frame(const label i) const { return frames_[i]; }

    //- Frame i with time(i) <= t < time(i+1) and the weight
    //  (t - t_i)/(t_i+1 - t_i) in [0, 1]; clamped before the first and
    //  after the last frame
    Tuple2<label, scalar> interval(const scalar t) const;
};

} // End namespace Foam

#endif
