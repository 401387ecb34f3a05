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

#include "readEnum.H"
#include "reebGraph.H"
#include "sectionDepth.H"
#include "levelPlanes.H"
#include "targetSurfaceCGAL.H"
#include "addToRunTimeSelectionTable.H"
#include "labelPairHashes.H"
#include "mathematicalConstants.H"

#include <CGAL/Polygon_2_algorithms.h>
#include <vector>

namespace Foam
{
namespace skeletonModels
{
    defineTypeNameAndDebug(reebGraph, 0);
    addToRunTimeSelectionTable(skeletonModel, reebGraph, dictionary);
}
}


namespace
{

using namespace Foam;

//- Union-find with path halving over piece indices
struct unionFind
{
    std::vector<label> parent;
    explicit unionFind(const label n) : parent(n) { for (label i = 0; i < n; ++i) parent[i] = i; }
    label find(label i)
    {
        while (parent[i] != i) { parent[i] = parent[parent[i]]; i = parent[i]; }
        return i;
    }
    void unite(const label a, const label b) { parent[find(a)] = find(b); }
};


//- Volume and first moments of a solid from its surface (see reebGraph.H)
struct moments
{
    scalar V = 0;
    vector M = Zero;

    void addTriangle(const vector& a, const vector& b, const vector& c)
    {
        const vector N = 0.5*((b - a) ^ (c - a));
        const vector g = (a + b + c)/3;
        const vector m[3] = {0.5*(a + b), 0.5*(b + c), 0.5*(c + a)};
        scalar xx = 0, yy = 0, xz = 0;
        for (const vector& mi : m)
        {
            xx += sqr(mi.x()); yy += sqr(mi.y()); xz += mi.x()*mi.z();
        }
        V += 0.5*(N.x()*g.x() + N.y()*g.y());
        M += vector(N.x()*xx/6, N.y()*yy/6, N.x()*xz/3);
    }

    //- Piece of triangle (a, b, c) with lo <= z <= hi, fanned into triangles
    void addClipped(const vector& a, const vector& b, const vector& c, const scalar lo, const scalar hi)
    {
        vector poly[7] = {a, b, c};
        label n = 3;
        auto clip = [&](const scalar z0, const scalar sign)
        {
            // Keep sign*(z - z0) >= 0 (Sutherland-Hodgman, one plane)
            vector out[7];
            label m = 0;
            for (label i = 0; i < n; ++i)
            {
                const vector& p = poly[i];
                const vector& q = poly[(i + 1) % n];
                const scalar dp = sign*(p.z() - z0), dq = sign*(q.z() - z0);
                if (dp >= 0) out[m++] = p;
                if ((dp >= 0) != (dq >= 0)) out[m++] = p + (dp/(dp - dq))*(q - p);
            }
            for (label i = 0; i < m; ++i) poly[i] = out[i];
            n = m;
        };
        if (lo > -VGREAT) clip(lo, 1);
        if (n && hi < VGREAT) clip(hi, -1);
        for (label i = 1; i + 1 < n; ++i) addTriangle(poly[0], poly[i], poly[i + 1]);
    }
};

} // End anonymous namespace


const Foam::Enum<Foam::skeletonModels::reebGraph::placement>
Foam::skeletonModels::reebGraph::placementNames
({
    { placement::centroid, "centroid" },
    { placement::inside, "inside" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::skeletonModels::reebGraph::reebGraph
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    skeletonModel(dict, surfaceDir),
    placement_(readEnum(placementNames, "nodePlacement", dict, placement::centroid))
{
    readSurface();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::skeleton Foam::skeletonModels::reebGraph::extract() const
{
    using Mesh = targetSurface::cgal::Mesh;
    const std::shared_ptr<const targetSurface>& surf = surface_;
    const targetSurface::cgal& S = surf->mesh();
    const Mesh& mesh = S.mesh;
    levelPlanes L(planes(*surf));
    const vector& d = L.direction();

    // Local coordinates (e1, e2, d) about the box centre: small numbers in
    // the second moments
    const point c0 = surf->bounds().centre();
    auto toLocal = [&](const point& p)
    {
        const vector r = p - c0;
        return vector(r & L.e1(), r & L.e2(), r & d);
    };
    auto toGlobal = [&](const vector& x)
    {
        return c0 + x.x()*L.e1() + x.y()*L.e2() + x.z()*d;
    };
    // Heights relative to the centre too (slices add h0 back)
    const scalar h0 = d & c0;
    L.setRange(L.zMin() - h0, L.zMax() - h0);

    std::vector<vector> X(mesh.number_of_vertices());
    for (const auto v : mesh.vertices())
    {
        X[v.idx()] = toLocal(targetSurface::cgal::toFoam(mesh.point(v)));
    }
    const label K = L.K();

    // Pieces: one per (face, slab it spans)
    const label nF = mesh.number_of_faces();
    std::vector<label> kLo(nF), kHi(nF), base(nF + 1, 0);
    std::vector<std::array<label, 3>> tri(nF);
    for (const auto f : mesh.faces())
    {
        label i = 0;
        scalar lo = VGREAT, hi = -VGREAT;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        {
            tri[f.idx()][i++] = v.idx();
            lo = min(lo, X[v.idx()].z());
            hi = max(hi, X[v.idx()].z());
        }
        kLo[f.idx()] = L.slab(lo);
        kHi[f.idx()] = L.slab(hi);
    }
    for (label f = 0; f < nF; ++f) base[f + 1] = base[f] + kHi[f] - kLo[f] + 1;
    auto piece = [&](const label f, const label k) { return base[f] + k - kLo[f]; };
    auto spans = [&](const label f, const label k) { return kLo[f] <= k && k <= kHi[f]; };

    unionFind pieces(base[nF]);
    for (const auto e : mesh.edges())
    {
        const auto h = mesh.halfedge(e);
        const label f = mesh.face(h).idx(), g = mesh.face(mesh.opposite(h)).idx();
        const scalar za = X[mesh.source(h).idx()].z(), zb = X[mesh.target(h).idx()].z();
        for (label k = L.slab(min(za, zb)); k <= L.slab(max(za, zb)); ++k)
        {
            pieces.unite(piece(f, k), piece(g, k));
        }
    }

    // The piece a contour runs through on slab k (-1: none found)
    auto pieceOf = [&](const pointField& loop, const label k)
    {
        forAll(loop, i)
        {
            const point mid = 0.5*(loop[i] + loop[loop.fcIndex(i)]);
            const label f = S.locate(mid).idx();
            if (spans(f, k)) return piece(f, k);
        }
        return label(-1);
    };

    // Level cuts: pieces closing onto one planar region are one solid.
    // A region is an outer loop and the loops directly inside it.
    struct region { label lower, upper; };
    DynamicList<region> regions;
    for (label k = 1; k < K; ++k)
    {
        const List<pointField> loops = surf->slice(d, h0 + L.plane(k));
        const label nL = loops.size();
        std::vector<std::vector<targetSurface::cgal::Kernel::Point_2>> poly(nL);
        for (label i = 0; i < nL; ++i)
        {
            for (const point& p : loops[i])
            {
                const vector x = toLocal(p);
                poly[i].emplace_back(x.x(), x.y());
            }
        }
        labelList depth(nL, Zero), parent(nL, -1);
        for (label i = 0; i < nL; ++i)
        {
            for (label j = 0; j < nL; ++j)
            {
                if
                (
                    i != j && poly[j].size() > 2
                 && CGAL::bounded_side_2(poly[j].begin(), poly[j].end(), poly[i][0])
                 == CGAL::ON_BOUNDED_SIDE
                )
                {
                    ++depth[i];
                }
            }
        }
        for (label i = 0; i < nL; ++i)
        {
            // The parent of a hole: the containing loop one level out
            for (label j = 0; j < nL && depth[i] % 2; ++j)
            {
                if
                (
                    depth[j] == depth[i] - 1
                 && CGAL::bounded_side_2(poly[j].begin(), poly[j].end(), poly[i][0])
                 == CGAL::ON_BOUNDED_SIDE
                )
                {
                    parent[i] = j;
                }
            }
        }
        labelList lower(nL), upper(nL);
        for (label i = 0; i < nL; ++i)
        {
            lower[i] = pieceOf(loops[i], k - 1);
            upper[i] = pieceOf(loops[i], k);
        }
        for (label i = 0; i < nL; ++i)
        {
            const label r = depth[i] % 2 ? parent[i] : i;
            if (r < 0 || lower[i] < 0 || upper[i] < 0 || lower[r] < 0 || upper[r] < 0)
            {
                WarningInFunction
                    << "Contour " << i << " of level " << k << " of "
                    << surf->file() << " could not be placed; ignored" << endl;
                continue;
            }
            pieces.unite(lower[i], lower[r]);
            pieces.unite(upper[i], upper[r]);
            if (r == i) regions.append(region{lower[i], upper[i]});
        }
    }

    // Nodes: one per solid component of each slab, with its moments
    std::vector<label> nodeOf(base[nF], -1);
    DynamicList<skeleton::node> nodes;
    std::vector<moments> mom;
    for (label f = 0; f < nF; ++f)
    {
        const auto& t = tri[f];
        for (label k = kLo[f]; k <= kHi[f]; ++k)
        {
            const label root = pieces.find(piece(f, k));
            if (nodeOf[root] < 0)
            {
                nodeOf[root] = nodes.size();
                skeleton::node nd;
                nd.level = k;
                nodes.append(nd);
                mom.emplace_back();
            }
            mom[nodeOf[root]].addClipped
            (
                X[t[0]], X[t[1]], X[t[2]],
                k > 0 ? L.plane(k) : -VGREAT,
                k < K - 1 ? L.plane(k + 1) : VGREAT
            );
        }
    }
    forAll(nodes, n)
    {
        const label k = nodes[n].level;
        const scalar V = mom[n].V;
        nodes[n].position = toGlobal(V > VSMALL ? mom[n].M/V : vector::zero);
        nodes[n].height = d & nodes[n].position;
        nodes[n].size = Foam::sqrt(max(V, 0.0)/(constant::mathematical::pi*(L.plane(k + 1) - L.plane(k))));
    }

    // Contours of each component on its slab's mid-plane
    for (label k = 0; k < K; ++k)
    {
        for (const pointField& loop : surf->slice(d, h0 + L.mid(k)))
        {
            const label p = pieceOf(loop, k);
            if (p >= 0) nodes[nodeOf[pieces.find(p)]].contours.append(loop);
        }
    }

    // A centroid outside its own piece (a slab piece wrapping a hole or
    // spanning two legs) moves to the piece's deepest point near it
    if (placement_ == placement::inside)
    {
        forAll(nodes, n)
        {
            skeleton::node& nd = nodes[n];
            const scalar hMid = h0 + L.mid(nd.level);
            const point onMid = nd.position + (hMid - (d & nd.position))*d;
            if
            (
                nd.contours.size()
             && !(surf->inside(nd.position) && sectionDepth::inLoops(onMid, nd.contours, L.e1(), L.e2()))
            )
            {
                nd.position = sectionDepth::deepestNear(*surf, nd.contours, nd.position, L.e1(), L.e2(), d, hMid);
                nd.height = d & nd.position;
            }
        }
    }

    // Edges: each region of a level cut joins the solids below and above it
    labelPairHashSet edgeSet;
    DynamicList<labelPair> edges;
    for (const region& r : regions)
    {
        const labelPair e(nodeOf[pieces.find(r.lower)], nodeOf[pieces.find(r.upper)]);
        if (edgeSet.insert(e)) edges.append(e);
    }

    return skeleton(typeName, d, std::move(nodes), std::move(edges), surf);
}


// ************************************************************************* //
