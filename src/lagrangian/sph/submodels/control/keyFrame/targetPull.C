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

#include "targetPull.H"
#include "keywords.H"
#include "targetSurface.H"

Foam::targetPull::targetPull(const dictionary& dict)
:
    attraction_(keywords::get<scalar>(dict, "attraction")),
    falloff_(keywords::get<scalar>(dict, "falloff"))
{
    if (!(attraction_ >= 0) || !(falloff_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "attraction " << attraction_ << " must be >= 0 [m/s^2] and"
            << " falloff " << falloff_ << " positive [m] (the distance"
            << " outside the target at which the pull reaches attraction)"
            << exit(FatalIOError);
    }
}


void Foam::targetPull::apply
(
    sphFluidState& s,
    const skeletonSequence& frames,
    const scalar t
) const
{
    if (attraction_ == 0) return;
    const Tuple2<label, scalar> iw = frames.interval(t);
    const label n = iw.first();
    const scalar w = iw.second();
    const targetSurface& A = *frames.frame(n).surface();
    const targetSurface& B = *frames.frame(min(n + 1, frames.size() - 1)).surface();

    // Signed distance and its unit gradient: along x - nearest outside,
    // against it inside (a nearest-point query, and an inside test unless
    // the sign is known: phiWas, the distance moved ago, keeps its sign
    // while |phiWas| > moved, a signed distance changing no faster than x)
    auto distance = []
    (
        const targetSurface& S, const point& x, vector& grad,
        const scalar phiWas = 0, const scalar moved = GREAT
    )
    {
        const vector r = x - S.nearest(x);
        const scalar d = mag(r);
        const bool in = mag(phiWas) > moved ? phiWas < 0 : S.inside(x);
        grad = (in ? -r : r)/max(d, VSMALL);
        return in ? -d : d;
    };

    const label n0 = s.size();
    label idMax = -1;
    for (const label id : s.id) idMax = max(idMax, id);
    if (x0_.size() <= idMax)
    {
        // New entries are stale by construction (frame -1)
        x0_.setSize(idMax + 1, Zero);
        phiA_.setSize(idMax + 1, Zero);
        phiB_.setSize(idMax + 1, Zero);
        gradA_.setSize(idMax + 1, Zero);
        gradB_.setSize(idMax + 1, Zero);
        frame0_.setSize(idMax + 1, -1);
    }
    // After the last frame A and B are one surface: B's entries copy A's
    const bool blend = &A != &B;
    // The trees' lazily built parts, before the parallel queries
    {
        vector g;
        distance(A, s.x[0], g);
        distance(B, s.x[0], g);
    }
    #pragma omp parallel for schedule(dynamic, 64)
    for (label i = 0; i < n0; ++i)
    {
        const label k = s.id[i];
        const scalar phiOld = (1 - w)*phiA_[k] + w*phiB_[k];
        // Since the last refresh; a new pair of frames knows no sign yet
        const scalar moved = frame0_[k] == n ? mag(s.x[i] - x0_[k]) : GREAT;
        if (moved > max(0.5*mag(phiOld), 0.25*falloff_))
        {
            x0_[k] = s.x[i];
            phiA_[k] = distance(A, s.x[i], gradA_[k], phiA_[k], moved);
            if (blend)
            {
                phiB_[k] = distance(B, s.x[i], gradB_[k], phiB_[k], moved);
            }
            else
            {
                phiB_[k] = phiA_[k];
                gradB_[k] = gradA_[k];
            }
            frame0_[k] = n;
        }
        const vector dx = s.x[i] - x0_[k];
        const scalar phiA = phiA_[k] + (gradA_[k] & dx);
        const scalar phiB = phiB_[k] + (gradB_[k] & dx);
        const scalar phi = (1 - w)*phiA + w*phiB;
        if (phi <= 0) continue;
        vector g = (1 - w)*gradA_[k] + w*gradB_[k];
        if (s.emptyDir >= 0) g[s.emptyDir] = 0;
        const scalar mg = mag(g);
        if (mg < SMALL) continue;
        s.a[i] -= attraction_*min(phi/falloff_, scalar(1))*g/mg;
    }
}
