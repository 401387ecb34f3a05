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

#include "skeleton.H"
#include "keywords.H"
#include "targetSurface.H"
#include "levelPlanes.H"
#include "mathematicalConstants.H"

const Foam::Enum<Foam::skeleton::nodeType> Foam::skeleton::nodeTypeNames
({
    { nodeType::end, "end" },
    { nodeType::regular, "regular" },
    { nodeType::split, "split" },
    { nodeType::merge, "merge" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::skeleton::skeleton
(
    const word& model,
    const vector& direction,
    DynamicList<node>&& nodes,
    DynamicList<labelPair>&& edges,
    const std::shared_ptr<const targetSurface>& surface
)
:
    model_(model),
    direction_(direction),
    surface_(surface)
{
    nodes_.transfer(nodes);
    edges_.transfer(edges);
    classify();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::skeleton::classify()
{
    labelList below(nodes_.size(), Zero), above(nodes_.size(), Zero);
    auto lower = [this](label a, label b)
    {
        const node& na = nodes_[a];
        const node& nb = nodes_[b];
        return na.level != nb.level ? na.level < nb.level : na.height < nb.height;
    };
    for (const labelPair& e : edges_)
    {
        if (lower(e.first(), e.second()))
        {
            ++above[e.first()]; ++below[e.second()];
        }
        else
        {
            ++below[e.first()]; ++above[e.second()];
        }
    }
    forAll(nodes_, i)
    {
        nodes_[i].type =
            below[i] + above[i] <= 1 ? nodeType::end
          : above[i] >= 2 ? nodeType::split
          : below[i] >= 2 ? nodeType::merge
          : nodeType::regular;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::skeleton::nComponents() const
{
    // Flood fill over an adjacency list
    labelListList adj(nodes_.size());
    for (const labelPair& e : edges_)
    {
        adj[e.first()].append(e.second());
        adj[e.second()].append(e.first());
    }
    labelList comp(nodes_.size(), -1);
    label nComp = 0;
    forAll(nodes_, seed)
    {
        if (comp[seed] >= 0) continue;
        DynamicList<label> stack(1, seed);
        comp[seed] = nComp;
        while (stack.size())
        {
            const label i = stack.remove();
            for (const label j : adj[i])
            {
                if (comp[j] < 0) { comp[j] = nComp; stack.append(j); }
            }
        }
        ++nComp;
    }
    return nComp;
}


Foam::label Foam::skeleton::nLoops() const
{
    return edges_.size() - nodes_.size() + nComponents();
}


Foam::label Foam::skeleton::count(const nodeType t) const
{
    label n = 0;
    for (const node& nd : nodes_) n += (nd.type == t);
    return n;
}


Foam::label Foam::skeleton::nearestNode(const point& p) const
{
    label best = -1;
    scalar d2 = VGREAT;
    forAll(nodes_, i)
    {
        const scalar di = magSqr(nodes_[i].position - p);
        if (di < d2) { d2 = di; best = i; }
    }
    return best;
}


Foam::scalar Foam::skeleton::contourDistance
(
    const label nodei,
    const point& p,
    const vector& dir
) const
{
    const vector& n = direction_;
    // The ray in the contour plane: drop the height component
    vector d = dir - (dir & n)*n;
    const scalar magD = mag(d);
    if (magD < VSMALL) return VGREAT;
    d /= magD;
    const vector e = n ^ d;

    scalar best = VGREAT;
    for (const pointField& loop : nodes_[nodei].contours)
    {
        // In-plane coordinates relative to p: s along the ray, q across it
        forAll(loop, k)
        {
            const vector a = loop[k] - p;
            const vector b = loop[loop.fcIndex(k)] - p;
            const scalar qa = a & e, qb = b & e;
            if ((qa > 0) == (qb > 0)) continue;
            const scalar w = qa/(qa - qb);
            const scalar s = (1 - w)*(a & d) + w*(b & d);
            if (s >= 0 && s < best) best = s;
        }
    }
    return best;
}


bool Foam::skeleton::criticalOnly
(
    const dictionary& dict,
    const word& defaultChoice
)
{
    const word which = keywords::getOrDefault<word>(dict, "nodes", defaultChoice);
    if (which != "critical" && which != "all")
    {
        FatalIOErrorInFunction(dict)
            << "nodes " << which << ": valid choices are critical (end, split,"
            << " merge) and all" << exit(FatalIOError);
    }
    return which == "critical";
}


Foam::labelList Foam::skeleton::selected(const bool criticalOnly) const
{
    DynamicList<label> taken;
    forAll(nodes_, c)
    {
        if (!criticalOnly || nodes_[c].type != nodeType::regular) taken.append(c);
    }
    return labelList(std::move(taken));
}


Foam::scalar Foam::skeleton::contourWeight
(
    const label nodei,
    const scalar kernelRadius,
    const label nDirs,
    const vector& planeNormal
) const
{
    // In-plane axes normal to the height direction; in 2D the one axis
    // in the run's plane, both ways
    const vector& n = direction_;
    const bool planar = mag(planeNormal) > VSMALL;
    const vector e1 =
        planar ? normalised(n ^ planeNormal) : levelPlanes::perpendicular(n);
    const vector e2 = planar ? vector::zero : n ^ e1;
    const label nRays = planar ? 2 : nDirs;
    const point& p = nodes_[nodei].position;

    scalar sum = 0;
    label hits = 0;
    for (label k = 0; k < nRays; ++k)
    {
        const scalar a = constant::mathematical::twoPi*k/nRays;
        const scalar rho = contourDistance(nodei, p, std::cos(a)*e1 + std::sin(a)*e2);
        if (rho < VGREAT)
        {
            sum += rho - kernelRadius;
            ++hits;
        }
    }
    return hits ? 1 + sum/hits/kernelRadius : 1;
}


Foam::scalar Foam::skeleton::signedDistance(const point& p) const
{
    if (surface_) return surface_->signedDistance(p);

    // A path: distance to the polyline through the nodes
    scalar d2 = VGREAT;
    for (const labelPair& e : edges_)
    {
        const point& a = nodes_[e.first()].position;
        const point& b = nodes_[e.second()].position;
        const vector ab = b - a;
        const scalar t = min(max(((p - a) & ab)/max(magSqr(ab), VSMALL), 0.0), 1.0);
        d2 = min(d2, magSqr(a + t*ab - p));
    }
    if (edges_.empty() && nodes_.size()) d2 = magSqr(nodes_[0].position - p);
    return Foam::sqrt(d2);
}


bool Foam::skeleton::inside(const point& p) const
{
    return surface_ && surface_->inside(p);
}


Foam::scalar Foam::skeleton::contourLength(const label nodei) const
{
    scalar L = 0;
    for (const pointField& loop : nodes_[nodei].contours)
    {
        forAll(loop, k) L += mag(loop[loop.fcIndex(k)] - loop[k]);
    }
    return L;
}


// ************************************************************************* //
