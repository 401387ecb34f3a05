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

#include "volumeParcels.H"
#include "targetSurface.H"
#include "mathematicalConstants.H"
#include "DynamicList.H"

void Foam::volumeParcels
(
    const targetSurface& target,
    const label n,
    const label emptyDir,
    const scalar planeCoord,
    pointField& centres,
    scalarField& h
)
{
    const label nD = emptyDir >= 0 ? 2 : 3;
    const boundBox bb = target.bounds();
    // Inside points of a lattice at spacing s (2D: in the run's plane)
    auto lattice = [&](const scalar s)
    {
        DynamicList<point> p;
        label steps[3];
        for (direction d = 0; d < 3; ++d)
        {
            steps[d] = label(d == emptyDir ? 0 : bb.span()[d]/s);
        }
        for (label i = 0; i <= steps[0]; ++i)
        for (label j = 0; j <= steps[1]; ++j)
        for (label k = 0; k <= steps[2]; ++k)
        {
            point x = bb.min() + s*vector(i + 0.5, j + 0.5, k + 0.5);
            if (emptyDir >= 0) x[emptyDir] = planeCoord;
            if (target.inside(x)) p.append(x);
        }
        return pointField(std::move(p));
    };
    // s for about 20 points per parcel: the volume (2D: the plane's
    // cross-section) from a coarse pass, over 20 n
    scalar extent = 1;
    for (direction d = 0; d < 3; ++d) if (d != emptyDir) extent *= bb.span()[d];
    const scalar s0 = Foam::pow(extent/(20.0*n), 1.0/nD);
    const scalar coarse = 2*s0;
    const scalar filled = lattice(coarse).size()*Foam::pow(coarse, nD);
    const scalar s = Foam::pow(max(filled, SMALL)/(20.0*n), 1.0/nD);
    const pointField p = lattice(s);
    const label M = p.size();
    const label nP = min(n, M);
    centres.setSize(nP);
    for (label c = 0; c < nP; ++c) centres[c] = p[(c*M)/nP];

    // Lloyd's iterations, then a power diagram (d^2 - w_c) whose weights
    // grow for parcels below the mean count and shrink above it, so the
    // parcels' volumes even out (capacity-constrained Voronoi, after
    // Balzer et al. 2009)
    labelList owner(M, -1);
    labelList count(nP, 0);
    scalarField w(nP, Zero);
    const scalar mean = scalar(M)/nP;
    const scalar r2 = sqr(s)*Foam::pow(mean, 2.0/nD);
    for (label iter = 0; iter < 80; ++iter)
    {
        const bool balance = iter >= 20;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < M; ++i)
        {
            label best = 0;
            scalar d2 = VGREAT;
            for (label c = 0; c < nP; ++c)
            {
                const scalar e = magSqr(p[i] - centres[c]) - w[c];
                if (e < d2) { d2 = e; best = c; }
            }
            owner[i] = best;
        }
        vectorField sum(nP, Zero);
        count = 0;
        forAll(p, i)
        {
            sum[owner[i]] += p[i];
            ++count[owner[i]];
        }
        forAll(centres, c) if (count[c]) centres[c] = sum[c]/count[c];
        if (balance)
        {
            forAll(w, c) w[c] += 0.1*r2*(mean - count[c])/mean;
        }
    }

    h.setSize(nP);
    const scalar cell = Foam::pow(s, nD);
    forAll(h, c)
    {
        const scalar v = max(count[c], label(1))*cell;
        h[c] =
            nD == 3
          ? Foam::cbrt(3*v/(4*constant::mathematical::pi))
          : Foam::sqrt(v/constant::mathematical::pi);
    }
}
