/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Neighbour-search tests: cellGrid against an O(N^2) brute force on random
    2D and 3D point sets with per-point h varying by a factor 4 (pairs within
    kappa max(h_i, h_j)): pairs() of one set and neighbours() of other query
    points, on grids with cells sized for half, all and 1.7 times the
    largest support (so queries scan from 1 to 8 cells out), over the
    points' box and over a smaller one (points clamped into the edge
    cells); and that sort()
    returns a stable permutation grouping points by grid cell.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "cellGrid.H"
#include "testPrint.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

using namespace Foam;

namespace
{

const scalar kappa = 2;

struct PointSet
{
    boundBox box;
    Vector<label> solD;
    pointField x;
    scalarField h;
};

// n random points in [0,1]x[0,0.6]x[0,0.4] (z = 0 in 2D), h in [h0, 4 h0]
PointSet randomPoints
(
    const label nDim, const label n, const scalar h0, const unsigned seed
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1), uh(h0, 4*h0);
    const point top(1, 0.6, nDim == 3 ? 0.4 : 0);
    PointSet s{boundBox(point::zero, top), Vector<label>(1, 1, nDim == 3 ? 1 : -1),
        pointField(n), scalarField(n)};
    for (label i = 0; i < n; ++i)
    {
        s.x[i] = point(u(gen)*top.x(), u(gen)*top.y(), u(gen)*top.z());
        s.h[i] = uh(gen);
    }
    return s;
}

template<class T>
Field<T> permuted(const Field<T>& f, const labelList& order)
{
    Field<T> g(order.size());
    forAll(order, k) g[k] = f[order[k]];
    return g;
}

// Brute-force neighbours of query point (xi, hi) among all of s.x
std::vector<label> bruteForce
(
    const point& xi, const scalar hi, const PointSet& s, const label self
)
{
    std::vector<label> nb;
    forAll(s.x, j)
    {
        if (j != self && mag(xi - s.x[j]) < kappa*std::max(hi, s.h[j])) nb.push_back(j);
    }
    return nb;
}

// cellGrid's neighbours of sorted query k, as sorted original indices
std::vector<label> gridList
(
    const neighbourList& nbr, const label k, const labelList& order
)
{
    std::vector<label> nb;
    for (label m = nbr.begin(k); m < nbr.end(k); ++m) nb.push_back(order[nbr[m]]);
    std::sort(nb.begin(), nb.end());
    return nb;
}

void checkAgainstBruteForce(const label nDim, const label n, const scalar h0)
{
    const PointSet s = randomPoints(nDim, n, h0, nDim);
    // The points' box, and one of its middle 60 %: the points beyond it
    // are clamped into the edge cells, which must reach to infinity
    const boundBox inner
    (
        s.box.min() + 0.2*s.box.span(), s.box.max() - 0.2*s.box.span()
    );
    for (const boundBox& box : {s.box, inner})
    for (const scalar supportFactor : {0.25, 1.0, 1.7})
    {
        cellGrid grid;
        grid.reset(box, supportFactor*kappa*max(s.h), s.solD);
        const labelList order = grid.sort(s.x);
        const pointField xs(permuted(s.x, order));
        const scalarField hs(permuted(s.h, order));

        neighbourList nbr;
        grid.pairs(xs, hs, kappa, nbr);
        ASSERT_EQ(nbr.size(), n);

        label nMismatch = 0, nPairs = 0;
        for (label k = 0; k < n; ++k)
        {
            const label i = order[k];
            const auto expect = bruteForce(s.x[i], s.h[i], s, i);
            nPairs += expect.size();
            if (gridList(nbr, k, order) != expect && ++nMismatch <= 5)
            {
                ADD_FAILURE()
                    << "point " << i << " at " << s.x[i] << ": grid finds "
                    << nbr.end(k) - nbr.begin(k) << " neighbours, brute force "
                    << expect.size();
            }
        }
        EXPECT_EQ(nMismatch, 0) << nDim << "D, support factor " << supportFactor;
        EXPECT_EQ(nbr.nPairs(), nPairs);
        // Not a trivial set: several neighbours each
        EXPECT_GT(nPairs, 5*n);

        // Query points that are not the sorted set, with and without
        // excluding equal indices
        PointSet q = randomPoints(nDim, 500, h0, nDim + 10);
        for (const bool excludeSelf : {false, true})
        {
            grid.neighbours(q.x, q.h, xs, hs, kappa, excludeSelf, nbr);
            label nMismatch = 0;
            forAll(q.x, k)
            {
                std::vector<label> expect = bruteForce(q.x[k], q.h[k], s, -1);
                if (excludeSelf && k < n)
                {
                    // Index k of the sorted set is point order[k]
                    expect.erase
                    (
                        std::remove(expect.begin(), expect.end(), order[k]),
                        expect.end()
                    );
                }
                if (gridList(nbr, k, order) != expect) ++nMismatch;
            }
            EXPECT_EQ(nMismatch, 0)
                << nDim << "D separate query points, excludeSelf " << excludeSelf;
        }
    }
}

} // End anonymous namespace


TEST(CellGrid, MatchesBruteForce2D)
{
    checkAgainstBruteForce(2, 3000, 0.01);
}


TEST(CellGrid, MatchesBruteForce3D)
{
    checkAgainstBruteForce(3, 4000, 0.02);
}


TEST(CellGrid, SortIsStablePermutationGroupedByCell)
{
    for (const label nDim : {2, 3})
    {
        const PointSet s = randomPoints(nDim, 3000, 0.02, 7);
        cellGrid grid;
        grid.reset(s.box, kappa*max(s.h), s.solD);
        const labelList order = grid.sort(s.x);

        // A permutation of 0..n-1
        labelList sorted(order);
        std::sort(sorted.begin(), sorted.end());
        ASSERT_EQ(sorted.size(), s.x.size());
        forAll(sorted, k) ASSERT_EQ(sorted[k], k);

        // The cell size is an implementation detail: support/m for a whole
        // m >= 1. Take the m whose cell count matches nCells()
        auto nCellsOf = [&](const scalar cs, const direction d)
        {
            return s.solD[d] < 0
              ? 1 : std::max(1, int(std::ceil(s.box.span()[d]/cs)));
        };
        scalar cs = 0;
        for (int m = 1; m <= 8 && cs == 0; ++m)
        {
            const scalar c = grid.support()/m;
            if (nCellsOf(c, 0)*nCellsOf(c, 1)*nCellsOf(c, 2) == grid.nCells()) cs = c;
        }
        ASSERT_GT(cs, 0) << "no cell size support/m matches nCells()";
        auto cellOf = [&](const point& p)
        {
            FixedList<label, 3> c;
            for (direction d = 0; d < 3; ++d)
            {
                const int i = int(std::floor((p[d] - s.box.min()[d])/cs));
                c[d] = std::min(nCellsOf(cs, d) - 1, std::max(0, i));
            }
            return c;
        };

        // Each cell's points form one contiguous run, in input order
        std::map<FixedList<label, 3>, label> runOfCell;
        label run = -1;
        for (label k = 0; k < order.size(); ++k)
        {
            const FixedList<label, 3> c = cellOf(s.x[order[k]]);
            const bool newRun = k == 0 || c != cellOf(s.x[order[k - 1]]);
            if (newRun)
            {
                ++run;
                EXPECT_TRUE(runOfCell.emplace(c, run).second)
                    << "cell " << c << " appears in two separate runs";
            }
            else
            {
                EXPECT_LT(order[k - 1], order[k]) << "sort is not stable";
            }
        }
        EXPECT_GT(run, 10);
    }
}
