/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Function
    Foam::minCostAssignment

Description
    Minimum-cost assignment (Hungarian method, Kuhn 1955 / Munkres 1957, in
    the O(n^2 m) potentials form) of n rows to n distinct columns of m >= n:
    returns the column of each row. Used to match control particles to the
    next key frame's critical points.

\*---------------------------------------------------------------------------*/

#ifndef minCostAssignment_H
#define minCostAssignment_H

#include "labelList.H"
#include "scalar.H"
#include <limits>
#include <vector>

namespace Foam
{

//- cost[r][c], r < n rows, c < m columns, n <= m
inline labelList minCostAssignment(const std::vector<std::vector<scalar>>& cost)
{
    const label n = cost.size();
    const label m = n ? cost[0].size() : 0;
    const scalar inf = std::numeric_limits<scalar>::max();

    // 1-based potentials u (rows), v (columns); p[c]: row matched to c
    std::vector<scalar> u(n + 1, 0), v(m + 1, 0);
    std::vector<label> p(m + 1, 0), way(m + 1, 0);
    for (label r = 1; r <= n; ++r)
    {
        p[0] = r;
        label c0 = 0;
        std::vector<scalar> minv(m + 1, inf);
        std::vector<bool> used(m + 1, false);
        do
        {
            used[c0] = true;
            const label r0 = p[c0];
            scalar delta = inf;
            label c1 = 0;
            for (label c = 1; c <= m; ++c)
            {
                if (used[c]) continue;
                const scalar cur = cost[r0 - 1][c - 1] - u[r0] - v[c];
                if (cur < minv[c]) { minv[c] = cur; way[c] = c0; }
                if (minv[c] < delta) { delta = minv[c]; c1 = c; }
            }
            for (label c = 0; c <= m; ++c)
            {
                if (used[c]) { u[p[c]] += delta; v[c] -= delta; }
                else minv[c] -= delta;
            }
            c0 = c1;
        } while (p[c0] != 0);
        do
        {
            const label c1 = way[c0];
            p[c0] = p[c1];
            c0 = c1;
        } while (c0);
    }
    labelList column(n, -1);
    for (label c = 1; c <= m; ++c)
    {
        if (p[c]) column[p[c] - 1] = c - 1;
    }
    return column;
}

} // End namespace Foam

#endif
