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
    (skeletonSequence: `target` holds the skeleton model's settings and the
    frames). The control particles start at the fluid particles nearest to
    the first frame's nodes (`nodes all`, default, or `critical`: end,
    split, merge) and move in straight lines, at constant speed, from the
    nodes of frame n to those of frame n+1 between the frames' times.

    Matching (our rule; the seed's predecessor could not match frames with
    different node counts): between frames with M and K nodes, the
    max(M, K) tracks are the minimum-cost assignment (Hungarian method,
    cost the squared distance) in which every node of both frames is used:
      - M >= K (merge): every control particle gets a node of frame n+1,
        every node of frame n+1 at least one particle; particles that
        share a node merge into one on arrival;
      - M < K (split): every node of frame n+1 gets a particle of frame n,
        every particle at least one node; a particle split into copies at
        frame n's time.
    (Nodes are repeated as columns, the repeats costing a constant extra,
    so the first copy of each is always taken first.)

    `edgeSpacing s` (default 0: nodes only) adds control particles along
    every skeleton edge, s kernel radii apart (the smaller end's kappa h),
    their lengths interpolated between the edge's nodes, and beyond each
    end node towards the tip, sized by their depth inside the target, so
    that the kernels' union covers the target between and beyond the
    nodes as well; they are matched with the nodes by the same rule.

    `parcels n` (default 0: the skeleton's nodes) puts the control
    particles on the frames' volumes instead: each frame cut into n parcels
    of about equal volume (volumeParcels.H), a control particle at each
    parcel's centroid with h = the parcel's equivalent radius, and frame
    n's parcels matched one to one with frame n+1's by the same
    minimum-cost rule, which for equal counts of equal volumes is a
    transport of the fluid's volume: fluid that fills a part of one frame
    is carried to where the next frame needs it.

    A control particle's kernel length fits its node's level contour: h_c
    = mean(rho_k)/kappa (skeleton::contourWeight, the contour model's
    w_c R), interpolated along the track, then (by default) scaled by
    the density weight (controlModel, `length`); `length fixed` takes `h`
    instead, as do nodes without contours (default 2 x the fluid's mean h).

        control
        {
            type    keyFrame;
            target
            {
                type    reebGraph;
                levels  8;
                frames
                (
                    { time 0;   surface sphere.stl; }
                    { time 0.5; surface torus.stl; }
                );
            }
            nodes           all;
            edgeSpacing     0.5;        // kernel radii; 0: nodes only
            parcels         0;          // n > 0: n volume parcels per frame
            shape           { attraction 20; falloff 0.01; } // targetPull.H
            interpretation  force;
            attraction      20;
            velocityGain    10;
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
