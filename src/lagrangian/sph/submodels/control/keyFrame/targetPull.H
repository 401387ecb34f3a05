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
    Foam::targetPull

Description
    The key-frame control's shape term (`shape { attraction 20; falloff
    0.01; }` in `control`): fluid outside the current target is pulled back
    along the target's signed-distance gradient,

        a_i -= attraction min(phi_i/falloff, 1) grad(phi)_i / |grad(phi)_i|,

    phi the signed distance (positive outside) blended between the two key
    frames about t, (1 - w) phi_n + w phi_n+1 as the skeletons are. Inside
    the target (phi <= 0) nothing acts, and the pull is capped at
    `attraction` from `falloff` out, so it gathers stray fluid without
    squeezing what is already in place (Thuerey et al. 2006's bounded
    attraction; Shi & Yu 2005's shape potential).

    Cost: each frame's exact phi_n (a distance and an inside query on its
    surface tree) is kept per particle and refreshed only when the
    particle has moved more than max(|phi|/2, falloff/4) since, or the
    pair of frames changed; in between each is extrapolated along its
    stored gradient (a signed distance changes at most as fast as the
    particle moves) and the two are blended at the current w, so the
    blend itself needs no query. A refresh skips the inside test while the
    particle has moved less than its last |phi_n| (the sign cannot have
    changed). Refreshes run in parallel.

SourceFiles
    targetPull.C

\*---------------------------------------------------------------------------*/

#ifndef targetPull_H
#define targetPull_H

#include "dictionary.H"
#include "sphFluidState.H"
#include "skeletonSequence.H"

namespace Foam
{

class targetPull
{
    const scalar attraction_;
    const scalar falloff_;

    //- Per particle id: where the distances were last computed, each
    //  frame's phi and gradient there (A: frame n, B: frame n+1), and n
    mutable pointField x0_;
    mutable scalarField phiA_, phiB_;
    mutable vectorField gradA_, gradB_;
    mutable labelList frame0_;

public:

    //- From the `shape` sub-dictionary
    explicit targetPull(const dictionary& dict);

    //- Add the pull towards the target at time t to s.a
    void apply(sphFluidState& s, const skeletonSequence& frames, const scalar t) const;
};

} // End namespace Foam

#endif
