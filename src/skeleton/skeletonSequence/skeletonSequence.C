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

#include "skeletonSequence.H"
#include "keywords.H"
#include "skeletonModel.H"

Foam::skeletonSequence::skeletonSequence
(
    const dictionary& dict,
    const fileName& surfaceDir
)
{
    const List<dictionary> frameDicts(keywords::dictList(dict, "frames"));
    if (frameDicts.empty())
    {
        FatalIOErrorInFunction(dict)
            << "frames: give at least one { time ...; surface ...; }"
            << exit(FatalIOError);
    }
    // Every time checked before any surface is read
    times_.setSize(frameDicts.size());
    forAll(frameDicts, i)
    {
        times_[i] = keywords::get<scalar>(frameDicts[i], "time");
        if (i > 0 && times_[i] <= times_[i - 1])
        {
            FatalIOErrorInFunction(dict)
                << "frames: times must increase; frame " << i << " has time "
                << times_[i] << " after " << times_[i - 1]
                << exit(FatalIOError);
        }
    }
    frames_.setSize(frameDicts.size());
    forAll(frameDicts, i)
    {
        dictionary frameDict(dict);
        frameDict.remove("frames");
        frameDict.merge(frameDicts[i]);
        frameDict.name() = dict.name() + "/frames/" + Foam::name(i);
        frames_.set(i, new skeleton(skeletonModel::New(frameDict, surfaceDir)->extract()));
        // The frame's model read the merged copy: its reads count in the
        // frame and in the shared entries, and the frame is checked here
        keywords::readThrough(frameDict, dict);
        keywords::readThrough(frameDict, frameDicts[i]);
        keywords::check(frameDicts[i]);
    }
}


Foam::Tuple2<Foam::label, Foam::scalar>
Foam::skeletonSequence::interval(const scalar t) const
{
    if (t <= times_.first()) return {0, 0};
    for (label i = 0; i + 1 < times_.size(); ++i)
    {
        if (t < times_[i + 1])
        {
            return {i, (t - times_[i])/(times_[i + 1] - times_[i])};
        }
    }
    return {times_.size() - 1, 0};
}


// ************************************************************************* //
