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
    Foam::controlModels::keyFrame

Description
    Object-guiding control (seed 2.3, 4.3): the fluid takes the shapes of
    key frames, closed surfaces with times, each with its own skeleton
    (skeletonSequence). Control particles start at the fluid particles
    nearest to the first frame's nodes and move in straight lines, at
    constant speed, to the next frame's nodes between the frames' times.
    Matching (ours): between frames of M and K nodes, max(M, K) tracks,
    the minimum-cost assignment (Hungarian method, squared distances) that
    uses every node of both frames: particles merge on arrival (M > K) or
    split at frame n's time (M < K); nodes are repeated as columns at a
    constant extra cost, so each node's first copy is taken first. h_c fits
    the node's level contour, mean(rho_k)/kappa (skeleton::contourWeight),
    interpolated along the track (controlModel's `length`). Edge particles,
    volume parcels, the rule in full: src/lagrangian/sph/README.md, "Control".

        control
        {
            type        keyFrame;
            target      { type reebGraph; levels 8; frames
                          ( { time 0; surface sphere.stl; }
                            { time 0.5; surface torus.stl; } ); }
            nodes       all;        // or critical (end, split, merge)
            edgeSpacing 0;          // kernel radii on the edges; 0: nodes
            parcels     0;          // n > 0: n equal-volume parcels a frame
            shape       { attraction 20; falloff 0.01; }    // targetPull.H
            // and controlModel's keywords (interpretation, attraction, ...)
        }

SourceFiles
    keyFrameControl.C

\*---------------------------------------------------------------------------*/

#ifndef controlModels_keyFrame_H
#define controlModels_keyFrame_H

#include "controlModel.H"
#include "skeletonSequence.H"
#include "labelPair.H"
#include "targetPull.H"

namespace Foam
{
namespace controlModels
{

class keyFrame
:
    public controlModel
{
    //- Straight track of one control particle between two frames
    struct track
    {
        point x0, x1;
        scalar h0, h1;
    };

    const skeletonSequence frames_;

    //- Control particles along the edges, this many kernel radii apart
    const scalar edgeSpacing_;

    //- Volume parcels per frame in place of the nodes (0: nodes)
    const label parcels_;

    //- The nodes taken from each frame: indices, positions, kernel lengths
    List<labelList> nodeIds_;
    List<pointField> nodes_;
    List<scalarField> nodeH_;

    //- tracks_[n]: between frames n and n+1
    List<List<track>> tracks_;

    //- The shape term (`shape { attraction; falloff; }`), if given
    autoPtr<targetPull> pull_;

    //- Append frame f's edge particles to its nodes (hAll: every node's
    //  kernel length)
    void addEdgeParticles(const label f, const scalarField& hAll);

    //- Tracks from points a (lengths ha) to frame n+1's nodes
    List<track> match(const pointField& a, const scalarField& ha, const label n) const;

public:

    TypeName("keyFrame");

    keyFrame(const dictionary& dict, const fileName& surfaceDir);

    //- The matching rule: (i, j) pairs, i in a, j in b, one per track,
    //  max(|a|, |b|) of them, every member of both used (see Description)
    static List<labelPair> matchNodes(const pointField& a, const pointField& b);

    //- The tracks between frames n and n+1 (for tests)
    label nTracks(const label n) const { return tracks_[n].size(); }

    virtual void initialise
    (
        const sphFluidState& s,
        const scalar t,
        const pointField& origins
    );

    virtual void move(const scalar t);

    //- The shape term, if there is one
    virtual void addShapeAccelerations(sphFluidState& s, const scalar t) const
    {
        if (pull_.valid()) pull_->apply(s, frames_, t);
    }
};

} // End namespace controlModels
} // End namespace Foam

#endif
