#include "wallSampler.H"
#include "wallPolyPatch.H"
#include "DynamicField.H"
#include "SubField.H"
#include "triPointRef.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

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

    const boundBox& bb = mesh.bounds();
    const point origin = bb.min() + 0.5*dx*vector::one;
    FixedList<label, 3> lo, hi;
    for (direction d = 0; d < 3; ++d)
    {
        lo[d] = label(floor((bb.min()[d] - thickness - origin[d])/dx));
        hi[d] = label(ceil((bb.max()[d] + thickness - origin[d])/dx));
        if (d == emptyDir) lo[d] = hi[d] = 0;
    }

    DynamicField<point> out;
    FixedList<label, 3> ijk;
    for (ijk[2] = lo[2]; ijk[2] <= hi[2]; ++ijk[2])
    for (ijk[1] = lo[1]; ijk[1] <= hi[1]; ++ijk[1])
    for (ijk[0] = lo[0]; ijk[0] <= hi[0]; ++ijk[0])
    {
        point p;
        for (direction d = 0; d < 3; ++d)
        {
            p[d] = d == emptyDir ? midPlane : origin[d] + ijk[d]*dx;
        }
        if (mesh.cellTree().findInside(p) >= 0) continue;

        // Brute force over the wall triangles: done once, at start-up
        scalar d2 = GREAT;
        for (const FixedList<point, 3>& t : tris)
        {
            const point q =
                triPointRef(t[0], t[1], t[2]).nearestPoint(p).rawPoint();
            d2 = min(d2, magSqr(p - q));
        }
        if (d2 < sqr(thickness)) out.append(p);
    }
    return pointField(std::move(out));
}
