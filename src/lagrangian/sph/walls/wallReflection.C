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

#include "wallReflection.H"
#include "wallSampler.H"
#include "SubField.H"
#include "DynamicField.H"

Foam::label Foam::wallReflection::cellOf(const point& p, const direction d) const
{
    const label i = label((p[d] - box_.min()[d])/cellSize_);
    return min(max(i, label(0)), n_[d] - 1);
}


template<class Visit>
void Foam::wallReflection::forTrianglesAt(const point& p, const Visit& visit) const
{
    const label c = cellOf(p, 0) + n_[0]*(cellOf(p, 1) + n_[1]*cellOf(p, 2));
    for (label k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
    {
        visit(cellTris_[k]);
    }
}


Foam::wallReflection::wallReflection
(
    const polyMesh& mesh,
    const scalar restitution
)
:
    box_(mesh.bounds()),
    restitution_(restitution)
{
    DynamicList<FixedList<point, 3>> tris;
    DynamicField<vector> normals;
    const pointField& pts = mesh.points();
    scalar edge = 0;
    for (const label patchi : wallSampler::wallPatches(mesh))
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        forAll(pp, facei)
        {
            const face& f = pp[facei];
            const point c = pp.faceCentres()[facei];
            const vector n = normalised(pp.faceAreas()[facei]);
            forAll(f, k)
            {
                FixedList<point, 3> t({c, pts[f[k]], pts[f[f.fcIndex(k)]]});
                tris.append(t);
                normals.append(n);
                edge = max(edge, mag(t[2] - t[1]));
            }
        }
    }
    tris_.transfer(tris);
    normals_.transfer(normals);

    // Cells at least one face edge wide and at most 128 across the box
    box_.inflate(1e-6);
    cellSize_ = max(edge, cmptMax(box_.span())/128);
    eps_ = 1e-9*cmptMax(box_.span());
    for (direction d = 0; d < 3; ++d)
    {
        n_[d] = max(label(1), label(ceil(box_.span()[d]/cellSize_)));
    }

    // Bin every triangle into the cells its (inflated) bounding box touches
    List<DynamicList<label>> bins(n_[0]*n_[1]*n_[2]);
    forAll(tris_, ti)
    {
        boundBox bb(tris_[ti][0], tris_[ti][0]);
        bb.add(tris_[ti][1]);
        bb.add(tris_[ti][2]);
        bb.inflate(0.05);
        FixedList<label, 3> lo, hi;
        for (direction d = 0; d < 3; ++d)
        {
            lo[d] = cellOf(bb.min(), d);
            hi[d] = cellOf(bb.max(), d);
        }
        for (label z = lo[2]; z <= hi[2]; ++z)
            for (label y = lo[1]; y <= hi[1]; ++y)
                for (label x = lo[0]; x <= hi[0]; ++x)
                    bins[x + n_[0]*(y + n_[1]*z)].append(ti);
    }
    cellStart_.setSize(bins.size() + 1);
    cellStart_[0] = 0;
    forAll(bins, c) cellStart_[c + 1] = cellStart_[c] + bins[c].size();
    cellTris_.setSize(cellStart_.last());
    forAll(bins, c)
    {
        std::copy(bins[c].begin(), bins[c].end(), cellTris_.begin() + cellStart_[c]);
    }
}


Foam::label Foam::wallReflection::firstHit
(
    const point& a,
    const point& b,
    scalar& tHit
) const
{
    const vector d = b - a;
    label best = -1;
    tHit = GREAT;
    auto test = [&](const label ti)
    {
        if ((d & normals_[ti]) <= 0) return;        // moving inwards
        const FixedList<point, 3>& T = tris_[ti];
        // Moeller-Trumbore segment/triangle test with a small tolerance so
        // a path through a shared edge is caught by one of its triangles
        const vector e1 = T[1] - T[0], e2 = T[2] - T[0];
        const vector pv = d ^ e2;
        const scalar det = e1 & pv;
        if (mag(det) < VSMALL) return;
        const scalar inv = 1/det;
        const vector tv = a - T[0];
        const scalar u = (tv & pv)*inv;
        if (u < -1e-9 || u > 1 + 1e-9) return;
        const vector qv = tv ^ e1;
        const scalar v = (d & qv)*inv;
        if (v < -1e-9 || u + v > 1 + 1e-9) return;
        const scalar t = (e2 & qv)*inv;
        if (t >= 0 && t <= 1 && t < tHit) { tHit = t; best = ti; }
    };
    forTrianglesAt(a, test);
    forTrianglesAt(b, test);
    return best;
}


bool Foam::wallReflection::constrain
(
    const point& xOld,
    point& xNew,
    vector& U
) const
{
    point a = xOld;
    bool hit = false;
    for (label iter = 0; iter < 4; ++iter)
    {
        scalar t;
        const label ti = firstHit(a, xNew, t);
        if (ti < 0) return hit;

        hit = true;
        const vector& n = normals_[ti];
        const point P = a + t*(xNew - a);
        xNew -= (2*((xNew - P) & n) + eps_)*n;
        const scalar un = U & n;
        if (un > 0) U -= (1 + restitution_)*un*n;
        a = P - eps_*n;
    }
    // Still crossing after several bounces (a sharp corner): stay put
    scalar t;
    if (firstHit(a, xNew, t) >= 0) xNew = xOld;
    return true;
}
