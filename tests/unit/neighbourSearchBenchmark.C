/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Neighbour-search benchmark (disabled test: prints figures, asserts only
    that both searches find the same pairs). Run by
    tests/benchmark/neighbourSearch.

    A 3D cloud with the spread of an adaptive run: 80 % of the points in a
    Gaussian blob (sigma 0.08) and 20 % uniform in the unit box, each with
    h = 1.3 (local spacing) from the known sampling density, clamped to
    [hMin, R hMin] with hMin the blob centre's. For R = 1, 2, 4, 8 it times
    one list build (best of 5, 2 threads if available) two ways:
      largest  one grid sized for the largest support, every particle
               scanning out to it (what the cloud did before);
      own      cells sized for the mean support, each particle scanning its
               own support, plus the transposed pairs (cellGrid::pairs).
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "cellGrid.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

using namespace Foam;

namespace
{

const scalar kappa = 2;

template<class F>
double bestSeconds(const F& f)
{
    double best = 1e30;
    for (int k = 0; k < 5; ++k)
    {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        const auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    }
    return best;
}

} // End anonymous namespace


TEST(NeighbourSearchBenchmark, DISABLED_VaryingSupport)
{
    const label n = 100000;
    const scalar sigma = 0.08, blob = 0.8;
    std::mt19937 gen(1);
    std::normal_distribution<double> gauss(0.5, sigma);
    std::uniform_real_distribution<double> u(0, 1);

    pointField x(n);
    scalarField nDensity(n);
    const scalar peak = n*blob/std::pow(2*M_PI*sigma*sigma, 1.5) + n*(1 - blob);
    for (label i = 0; i < n; ++i)
    {
        point p;
        do
        {
            p = i < blob*n ? point(gauss(gen), gauss(gen), gauss(gen))
              : point(u(gen), u(gen), u(gen));
        } while (p.x() < 0 || p.x() > 1 || p.y() < 0 || p.y() > 1 || p.z() < 0 || p.z() > 1);
        x[i] = p;
        const scalar r2 = magSqr(p - point(0.5, 0.5, 0.5));
        nDensity[i] =
            n*blob*std::exp(-0.5*r2/(sigma*sigma))/std::pow(2*M_PI*sigma*sigma, 1.5)
          + n*(1 - blob);
    }
    const scalarField hFree(1.3*pow(nDensity, -1.0/3.0));
    const scalar hMin = 1.3*std::pow(peak, -1.0/3.0);
    const boundBox box(point::zero, point::one);
    const Vector<label> solD(1, 1, 1);

    std::printf("neighbourSearch: %d points (3D), list build seconds, best of 5\n", int(n));
    std::printf("%6s %12s %12s %10s %10s %8s\n", "R", "pairs", "mean pairs", "largest", "own", "speedup");
    for (const scalar R : {1.0, 2.0, 4.0, 8.0})
    {
        const scalarField h(min(max(hFree, hMin), R*hMin));

        // A grid with cells for the given support, and the points sorted on it
        struct Sorted { cellGrid grid; pointField x; scalarField h; };
        auto sortedOn = [&](const scalar support)
        {
            Sorted s;
            s.grid.reset(box, support, solD);
            const labelList order = s.grid.sort(x);
            s.x = pointField(x, order);
            s.h = scalarField(h, order);
            return s;
        };
        const Sorted L = sortedOn(kappa*max(h)), O = sortedOn(kappa*average(h));
        neighbourList a, b;
        const double tLargest = bestSeconds
        (
            [&]{ L.grid.neighbours(L.x, L.h, L.x, L.h, kappa, true, a); }
        );
        const double tOwn = bestSeconds([&]{ O.grid.pairs(O.x, O.h, kappa, b); });

        EXPECT_EQ(a.nPairs(), b.nPairs()) << "R " << R;
        std::printf
        (
            "%6.0f %12d %12.1f %10.4f %10.4f %8.2f\n",
            R, int(b.nPairs()), double(b.nPairs())/n, tLargest, tOwn, tLargest/tOwn
        );
    }
}
