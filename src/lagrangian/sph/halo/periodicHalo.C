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

#include "periodicHalo.H"
#include "cyclicPolyPatch.H"
#include "SubField.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::periodicHalo::periodicHalo(const polyMesh& mesh)
{
    DynamicList<plane> planes;
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    forAll(patches, patchi)
    {
        if (!isA<cyclicPolyPatch>(patches[patchi])) continue;
        const cyclicPolyPatch& pp = refCast<const cyclicPolyPatch>(patches[patchi]);
        const cyclicPolyPatch& nb = pp.neighbPatch();
        if (pp.transform() == coupledPolyPatch::ROTATIONAL || !pp.parallel())
        {
            FatalErrorInFunction
                << "cyclic patch " << pp.name() << " is rotational: SPH"
                << " images need a translation (transform translational;"
                << " separationVector ...;)" << exit(FatalError);
        }
        if (pp.empty()) continue;

        // Area-weighted centres and normals of the two sides: the shift
        // carries this side's plane onto the partner's
        const scalar a = sum(pp.magFaceAreas()), an = sum(nb.magFaceAreas());
        const point c = sum(pp.magFaceAreas()*pp.faceCentres())/a;
        const point cn = sum(nb.magFaceAreas()*nb.faceCentres())/an;
        const vector n = normalised(sum(pp.faceAreas()));
        forAll(pp, facei)
        {
            const vector nf = normalised(pp.faceAreas()[facei]);
            const scalar off = mag((pp.faceCentres()[facei] - c) & n);
            if ((nf & n) < 1 - 1e-8 || off > 1e-8*Foam::sqrt(a))
            {
                FatalErrorInFunction
                    << "cyclic patch " << pp.name() << " is not planar (face "
                    << facei << "): SPH periodic images need a flat cyclic"
                    << " pair" << exit(FatalError);
            }
        }
        planes.append(plane{pp.name(), c, n, cn - c});
    }
    planes_.transfer(planes);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::point Foam::periodicHalo::wrapped(const point& p) const
{
    // Twice: a particle through a corner crosses two planes
    point q = p;
    for (label pass = 0; pass < 2; ++pass)
    {
        for (const plane& P : planes_)
        {
            if (past(P, q) > 0) q += P.d;
        }
    }
    return q;
}


void Foam::periodicHalo::wrap(UList<point>& x) const
{
    if (!active()) return;
    const label n = x.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i) x[i] = wrapped(x[i]);
}


void Foam::periodicHalo::images
(
    const UList<point>& x,
    const scalar reach,
    labelList& source,
    vectorField& shift
) const
{
    DynamicList<label> src;
    DynamicList<vector> sh;
    // Candidates: the particles, then each image made so far, so a
    // particle near two planes gets its image through both (a corner);
    // only from the inner side of a plane, or an image would come back
    for (const plane& P : planes_)
    {
        const label nCandidates = x.size() + src.size();
        for (label k = 0; k < nCandidates; ++k)
        {
            const label i = k < x.size() ? k : src[k - x.size()];
            const vector s = k < x.size() ? Zero : sh[k - x.size()];
            const scalar inside = -past(P, x[i] + s);
            if (inside >= 0 && inside < reach)
            {
                src.append(i);
                sh.append(s + P.d);
            }
        }
    }
    source.transfer(src);
    shift = vectorField(std::move(sh));
}


Foam::pointField Foam::periodicHalo::withImages
(
    const pointField& x,
    const scalar reach
) const
{
    // Points past a cyclic plane (wall layers run on past a patch's end
    // to fill a corner) go: the partner side's images stand for them
    DynamicList<point> in(x.size());
    for (const point& p : x)
    {
        bool inside = true;
        for (const plane& P : planes_) inside = inside && past(P, p) <= 0;
        if (inside) in.append(p);
    }
    labelList source;
    vectorField shift;
    images(in, reach, source, shift);
    pointField all(in.size() + source.size());
    SubList<point>(all, in.size()) = in;
    forAll(source, k) all[in.size() + k] = in[source[k]] + shift[k];
    return all;
}


// ************************************************************************* //
