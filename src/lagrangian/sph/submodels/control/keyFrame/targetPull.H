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
    The key-frame control's shape term (Thuerey et al. 2006's bounded
    attraction; Shi & Yu 2005's shape potential): fluid outside the target
    is pulled back along the signed distance's gradient,
        a_i -= attraction min(phi_i/falloff, 1) grad(phi)_i/|grad(phi)_i|,
    phi (positive outside) blended between the two key frames about t,
    (1 - w) phi_n + w phi_n+1, as the skeletons are. Nothing acts inside
    and the pull is capped, so it gathers stray fluid without squeezing.
    Each frame's exact phi_n is kept per particle and refreshed (in
    parallel) only once the particle has moved more than max(|phi|/2,
    falloff/4) or the frame pair changed; in between it is extrapolated
    along its stored gradient (a signed distance changes no faster than
    the particle moves), and the inside test is skipped while the particle
    has moved less than |phi_n|.

        shape { attraction 20; falloff 0.01; }   // in control; both required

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
