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

#include "wallSampler.H"
#include "wallPolyPatch.H"
#include "DynamicField.H"
#include "SubField.H"
#include "triPointRef.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "HashTable.H"

Foam::labelList Foam::wallSampler::wallPatches(const polyMesh& mesh)
{
    DynamicList<label> walls;
    forAll(mesh.boundaryMesh(), patchi)
    {
        if (isA<wallPolyPatch>(mesh.boundaryMesh()[patchi]))
        {
            walls.append(patchi);
        }
    }
    return labelList(std::move(walls));
}


bool Foam::wallSampler::insideFace
(
    const point& p,
    const point& c,
    const vector& n,
    const UList<point>& pts,
    const scalar tol
)
{
    // Fan of triangles round the face centre: p is inside one of them
    forAll(pts, k)
    {
        const point& a = pts[k];
        const point& b = pts[pts.fcIndex(k)];
        const scalar area = ((a - c) ^ (b - c)) & n;
        if (mag(area) < VSMALL) continue;
        const scalar u = (((a - p) ^ (b - p)) & n)/area;
        const scalar v = (((b - p) ^ (c - p)) & n)/area;
        const scalar w = 1 - u - v;
        if (u >= -tol && v >= -tol && w >= -tol) return true;
    }
    return false;
}


Foam::pointField Foam::wallSampler::sample
(
    const polyMesh& mesh,
    const scalar spacing,
    const label emptyDir,
    const scalar midPlane
)
{
    DynamicField<point> samples;
    const pointField& meshPoints = mesh.points();

    for (const label patchi : wallPatches(mesh))
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        forAll(pp, facei)
        {
            const pointField pts(pp[facei].points(meshPoints));
            const point c = pp.faceCentres()[facei];
            const vector n = normalised(pp.faceAreas()[facei]);

            if (emptyDir >= 0)
            {
                // 2D: the face's in-plane tangent, sampled along one line
                vector e(Zero);
                e[emptyDir] = 1;
                const vector t = normalised(n ^ e);
                scalar s0 = GREAT, s1 = -GREAT;
                for (const point& q : pts)
                {
                    s0 = min(s0, (q - c) & t);
                    s1 = max(s1, (q - c) & t);
                }
                const label nk = max(label(1), label(round((s1 - s0)/spacing)));
                const scalar ds = (s1 - s0)/nk;
                for (label k = 0; k < nk; ++k)
                {
                    point q = c + (s0 + (k + 0.5)*ds)*t;
                    q[emptyDir] = midPlane;
                    samples.append(q);
                }
                continue;
            }

            // 3D: lattice in the face's own frame, kept if inside the face
            const vector e1 = normalised(pts[1] - pts[0]);
            const vector e2 = normalised(n ^ e1);
            scalar a0 = GREAT, a1 = -GREAT, b0 = GREAT, b1 = -GREAT;
            for (const point& q : pts)
            {
                a0 = min(a0, (q - c) & e1); a1 = max(a1, (q - c) & e1);
                b0 = min(b0, (q - c) & e2); b1 = max(b1, (q - c) & e2);
            }
            const label na = max(label(1), label(round((a1 - a0)/spacing)));
            const label nb = max(label(1), label(round((b1 - b0)/spacing)));
            for (label i = 0; i < na; ++i)
            {
                for (label j = 0; j < nb; ++j)
                {
                    const point q =
                        c + (a0 + (i + 0.5)*(a1 - a0)/na)*e1
                          + (b0 + (j + 0.5)*(b1 - b0)/nb)*e2;
                    if (insideFace(q, c, n, pts, 1e-9))
                    {
                        samples.append(q);
                    }
                }
            }
        }
    }
    return pointField(std::move(samples));
}


Foam::pointField Foam::wallSampler::layers
(
    const polyMesh& mesh,
    const scalar dx,
    const scalar thickness,
    const label emptyDir,
    const scalar midPlane
)
{
    // Wall faces as triangles round their centres
    DynamicList<FixedList<point, 3>> tris;
    const pointField& pts = mesh.points();
    for (const label patchi : wallPatches(mesh))
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        forAll(pp, facei)
        {
            const face& f = pp[facei];
            forAll(f, k)
            {
                tris.append
                (
                    FixedList<point, 3>
                    ({pp.faceCentres()[facei], pts[f[k]], pts[f[f.fcIndex(k)]]})
                );
            }
        }
    }

    // Lattice points near each triangle, with their distance to the
    // nearest one: only points within thickness of a wall are visited
    const boundBox& bb = mesh.bounds();
    const point origin = bb.min() + 0.5*dx*vector::one;
    typedef FixedList<label, 3> ijkType;
    HashTable<scalar, ijkType, ijkType::Hash<>> nearest;
    auto pointAt = [&](const ijkType& ijk)
    {
        point p;
        for (direction d = 0; d < 3; ++d)
        {
            p[d] = d == emptyDir ? midPlane : origin[d] + ijk[d]*dx;
        }
        return p;
    };
    for (const FixedList<point, 3>& t : tris)
    {
        ijkType lo, hi;
        for (direction d = 0; d < 3; ++d)
        {
            const scalar a = min(t[0][d], min(t[1][d], t[2][d])) - thickness;
            const scalar b = max(t[0][d], max(t[1][d], t[2][d])) + thickness;
            lo[d] = label(floor((a - origin[d])/dx));
            hi[d] = label(ceil((b - origin[d])/dx));
            if (d == emptyDir) lo[d] = hi[d] = 0;
        }
        const triPointRef tri(t[0], t[1], t[2]);
        ijkType ijk;
        for (ijk[2] = lo[2]; ijk[2] <= hi[2]; ++ijk[2])
        for (ijk[1] = lo[1]; ijk[1] <= hi[1]; ++ijk[1])
        for (ijk[0] = lo[0]; ijk[0] <= hi[0]; ++ijk[0])
        {
            const point p = pointAt(ijk);
            const scalar d2 = magSqr(p - tri.nearestPoint(p).rawPoint());
            auto iter = nearest.find(ijk);
            if (!iter.found()) nearest.insert(ijk, d2);
            else if (d2 < iter()) iter() = d2;
        }
    }

    // Keep those behind the walls (outside the mesh), in lattice order
    List<ijkType> keys(nearest.sortedToc());
    DynamicField<point> out;
    for (const ijkType& ijk : keys)
    {
        const point p = pointAt(ijk);
        if (nearest[ijk] < sqr(thickness) && mesh.cellTree().findInside(p) < 0)
        {
            out.append(p);
        }
    }
    return pointField(std::move(out));
}
