#include "targetPull.H"
#include "targetSurface.H"

Foam::targetPull::targetPull(const dictionary& dict)
:
    attraction_(dict.get<scalar>("attraction")),
    falloff_(dict.get<scalar>("falloff"))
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
    // against it inside (one nearest-point query and one inside test)
    auto distance = [](const targetSurface& S, const point& x, vector& grad)
    {
        const vector r = x - S.nearest(x);
        const scalar d = mag(r);
        const bool in = S.inside(x);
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
        phi0_.setSize(idMax + 1, Zero);
        grad0_.setSize(idMax + 1, Zero);
        frame0_.setSize(idMax + 1, -1);
        w0_.setSize(idMax + 1, Zero);
    }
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
        const scalar moved = mag(s.x[i] - x0_[k]);
        if
        (
            frame0_[k] != n || mag(w - w0_[k]) > 0.01
         || moved > max(0.5*mag(phi0_[k]), 0.25*falloff_)
        )
        {
            vector gA, gB(Zero);
            scalar phi = distance(A, s.x[i], gA);
            if (w > 0) phi = (1 - w)*phi + w*distance(B, s.x[i], gB);
            x0_[k] = s.x[i];
            phi0_[k] = phi;
            grad0_[k] = (1 - w)*gA + w*gB;
            frame0_[k] = n;
            w0_[k] = w;
        }
        vector g = grad0_[k];
        const scalar phi = phi0_[k] + (g & (s.x[i] - x0_[k]));
        if (phi <= 0) continue;
        if (s.emptyDir >= 0) g[s.emptyDir] = 0;
        const scalar mg = mag(g);
        if (mg < SMALL) continue;
        s.a[i] -= attraction_*min(phi/falloff_, scalar(1))*g/mg;
    }
}
