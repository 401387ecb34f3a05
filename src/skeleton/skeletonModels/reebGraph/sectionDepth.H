/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Namespace
    Foam::sectionDepth

Description
    A Reeb-graph node's interior point (reebGraph's `nodePlacement inside`):
    the point of the node's mid-plane cross-section, inside its loops and
    the surface, that is deepest in the surface near the section's
    centroid.

\*---------------------------------------------------------------------------*/

#ifndef sectionDepth_H
#define sectionDepth_H

#include "targetSurface.H"
#include "pointField.H"

namespace Foam
{
namespace sectionDepth
{

//- Even-odd inside test of p against closed loops, in the plane (e1, e2)
inline bool inLoops(const point& p, const List<pointField>& loops, const vector& e1, const vector& e2)
{
    const scalar u = p & e1, v = p & e2;
    bool in = false;
    for (const pointField& loop : loops)
    {
        forAll(loop, i)
        {
            const point& a = loop[i];
            const point& b = loop[loop.fcIndex(i)];
            const scalar va = a & e2, vb = b & e2;
            if ((va > v) != (vb > v))
            {
                const scalar ua = a & e1, ub = b & e1;
                if (u < ua + (v - va)/(vb - va)*(ub - ua)) in = !in;
            }
        }
    }
    return in;
}


//- The deepest point of a node's mid-plane cross-section near its
//  centroid c: maximises depth - |p - c|/2 over a grid on the section's
//  box, refined twice round the best (depth: minus the signed distance)
inline point deepestNear
(
    const targetSurface& surf,
    const List<pointField>& loops,
    const point& c,
    const vector& e1,
    const vector& e2,
    const vector& d,
    const scalar hMid
)
{
    scalar uMin = VGREAT, uMax = -VGREAT, vMin = VGREAT, vMax = -VGREAT;
    for (const pointField& loop : loops)
    {
        for (const point& p : loop)
        {
            uMin = min(uMin, p & e1); uMax = max(uMax, p & e1);
            vMin = min(vMin, p & e2); vMax = max(vMax, p & e2);
        }
    }
    auto at = [&](const scalar u, const scalar v) { return u*e1 + v*e2 + hMid*d; };
    point best = c;
    scalar bestScore = -VGREAT;
    scalar uc = 0.5*(uMin + uMax), vc = 0.5*(vMin + vMax);
    scalar du = 0.5*(uMax - uMin), dv = 0.5*(vMax - vMin);
    for (label round = 0; round < 3; ++round)
    {
        const label n = round ? 8 : 32;
        for (label i = 0; i <= n; ++i)
        {
            for (label j = 0; j <= n; ++j)
            {
                const point p = at(uc + du*(2.0*i/n - 1), vc + dv*(2.0*j/n - 1));
                if (!inLoops(p, loops, e1, e2) || !surf.inside(p)) continue;
                const scalar score = -surf.signedDistance(p) - 0.5*mag(p - c);
                if (score > bestScore) { bestScore = score; best = p; }
            }
        }
        uc = best & e1; vc = best & e2;
        du /= n/2.0; dv /= n/2.0;
    }
    return best;
}

} // End namespace sectionDepth
} // End namespace Foam

#endif
