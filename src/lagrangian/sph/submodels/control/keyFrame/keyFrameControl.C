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

#include "keyFrameControl.H"
#include "keywords.H"
#include "minCostAssignment.H"
#include "volumeParcels.H"
#include "targetSurface.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace controlModels
{
    defineTypeNameAndDebug(keyFrame, 0);
    addToRunTimeSelectionTable(controlModel, keyFrame, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::controlModels::keyFrame::keyFrame
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    controlModel(dict, surfaceDir),
    frames_(keywords::subDict(dict, "target"), surfaceDir),
    edgeSpacing_(keywords::getOrDefault<scalar>(dict, "edgeSpacing", 0)),
    parcels_(keywords::getOrDefault<label>(dict, "parcels", 0)),
    pull_(keywords::found(dict, "shape") ? new targetPull(keywords::subDict(dict, "shape")) : nullptr)
{
    if (frames_.size() < 2)
    {
        FatalIOErrorInFunction(keywords::subDict(dict, "target"))
            << "frames: key-frame control needs at least 2 frames, got "
            << frames_.size() << exit(FatalIOError);
    }
    // Below a tenth of a kernel radius the edge particles only multiply
    // the cost (1e-9 would place billions)
    if (!(edgeSpacing_ == 0 || (edgeSpacing_ >= 0.1 && edgeSpacing_ <= 100)))
    {
        FatalIOErrorInFunction(dict)
            << "edgeSpacing " << edgeSpacing_ << " must be 0 or in [0.1, 100] (kernel radii"
            << " between control particles along the skeleton's edges;"
            << " 0: nodes only)" << exit(FatalIOError);
    }
    if (parcels_ < 0 || (parcels_ > 0 && edgeSpacing_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "parcels " << parcels_ << ": the number of volume parcels per"
            << " frame must be >= 0 (0: the skeleton's nodes), and it replaces"
            << " the nodes, so edgeSpacing cannot go with it" << exit(FatalIOError);
    }
    const bool critical = skeleton::criticalOnly(dict, "all");
    nodeIds_.setSize(frames_.size());
    nodes_.setSize(frames_.size());
    forAll(nodeIds_, f)
    {
        const skeleton& sk = frames_.frame(f);
        nodeIds_[f] = sk.selected(critical);
        if (nodeIds_[f].empty())
        {
            FatalIOErrorInFunction(dict)
                << "frame " << f << " (time " << frames_.time(f) << ") has no "
                << (critical ? "critical " : "") << "node" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::List<Foam::labelPair> Foam::controlModels::keyFrame::matchNodes
(
    const pointField& a,
    const pointField& b
)
{
    // Rows are the larger set; the smaller one's members repeat as columns,
    // each repeat after the first costing `extra` (more than any matching),
    // so every member of both sets is used
    const bool merge = a.size() >= b.size();
    const pointField& rows = merge ? a : b;
    const pointField& cols = merge ? b : a;
    const label nR = rows.size(), nC = cols.size();
    const label copies = (nR + nC - 1)/nC;
    scalar worst = 0;
    for (const point& r : rows) for (const point& c : cols) worst = max(worst, magSqr(r - c));
    const scalar extra = (worst + 1)*(nR + 1);
    std::vector<std::vector<scalar>> cost(nR, std::vector<scalar>(nC*copies));
    for (label r = 0; r < nR; ++r)
    {
        for (label c = 0; c < nC*copies; ++c)
        {
            cost[r][c] = magSqr(rows[r] - cols[c % nC]) + (c >= nC ? extra : 0);
        }
    }
    const labelList col = minCostAssignment(cost);
    List<labelPair> ij(nR);
    forAll(ij, r)
    {
        const label c = col[r] % nC;
        ij[r] = merge ? labelPair(r, c) : labelPair(c, r);
    }
    return ij;
}


void Foam::controlModels::keyFrame::addEdgeParticles
(
    const label f,
    const scalarField& hAll
)
{
    if (edgeSpacing_ <= 0) return;
    const skeleton& sk = frames_.frame(f);
    DynamicList<point> x(nodes_[f]);
    DynamicList<scalar> h(nodeH_[f]);
    for (const labelPair& e : sk.edges())
    {
        const point& a = sk.nodes()[e.first()].position;
        const point& b = sk.nodes()[e.second()].position;
        const scalar ha = hAll[e.first()], hb = hAll[e.second()];
        const scalar step = edgeSpacing_*sphKernel::kappa*min(ha, hb);
        const label nIn = ceil(mag(b - a)/step) - 1;
        // A kernel that reaches the contour at its own height leaves the
        // rim between two of them bare: widen each by half the spacing
        const scalar halfGap = 0.5*mag(b - a)/(nIn + 1)/sphKernel::kappa;
        for (label k = 1; k <= nIn; ++k)
        {
            const scalar w = scalar(k)/(nIn + 1);
            x.append((1 - w)*a + w*b);
            h.append(hypot((1 - w)*ha + w*hb, halfGap));
        }
    }
    // Beyond each end node, towards the tip: the contours stop at the
    // slab's mid-plane, so these take the depth inside the target (the
    // inscribed sphere) as their kernel radius, until it is a quarter of
    // the node's
    labelList degree(sk.size(), 0);
    labelList other(sk.size(), -1);
    for (const labelPair& e : sk.edges())
    {
        ++degree[e.first()];
        ++degree[e.second()];
        other[e.first()] = e.second();
        other[e.second()] = e.first();
    }
    forAll(degree, c)
    {
        if (degree[c] != 1) continue;
        const point& a = sk.nodes()[c].position;
        const vector d = normalised(a - sk.nodes()[other[c]].position);
        const scalar step = edgeSpacing_*sphKernel::kappa*hAll[c];
        for (label k = 1; ; ++k)
        {
            const point p = a + k*step*d;
            const scalar hp = -sk.signedDistance(p)/sphKernel::kappa;
            if (hp < 0.25*hAll[c]) break;
            x.append(p);
            h.append(hp);
        }
    }
    nodes_[f].transfer(x);
    nodeH_[f].transfer(h);
}


Foam::List<Foam::controlModels::keyFrame::track>
Foam::controlModels::keyFrame::match
(
    const pointField& a,
    const scalarField& ha,
    const label n
) const
{
    const pointField& b = nodes_[n + 1];
    const scalarField& hb = nodeH_[n + 1];
    const List<labelPair> ij = matchNodes(a, b);
    List<track> t(ij.size());
    forAll(t, k)
    {
        const label i = ij[k].first(), j = ij[k].second();
        t[k] = track{a[i], b[j], ha[i], hb[j]};
    }
    return t;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::controlModels::keyFrame::initialise
(
    const sphFluidState& s,
    const scalar t,
    const pointField& origins
)
{
    // Kernel lengths that fit each node's level contour (in 2D, in the
    // run's plane), unless `length fixed`
    vector normal(Zero);
    if (s.emptyDir >= 0) normal[s.emptyDir] = 1;
    const scalar hDefault = defaultLength(s);
    nodeH_.setSize(frames_.size());
    forAll(nodeH_, f)
    {
        const skeleton& sk = frames_.frame(f);
        if (parcels_ > s.size())
        {
            FatalIOErrorInFunction(dict_)
                << "parcels " << parcels_ << " is out of range [0, " << s.size()
                << "]: a parcel holds at least one of the " << s.size()
                << " fluid particles" << exit(FatalIOError);
        }
        if (parcels_ > 0)
        {
            volumeParcels
            (
                *sk.surface(), parcels_, s.emptyDir,
                s.emptyDir >= 0 && s.size() ? s.x[0][s.emptyDir] : 0,
                nodes_[f], nodeH_[f]
            );
            continue;
        }
        scalarField hAll(sk.size());
        forAll(hAll, c)
        {
            hAll[c] =
                length_ == lengthType::fixed || sk.nodes()[c].contours.empty()
              ? hDefault
              : sk.contourWeight(c, 1, 16, normal)/sphKernel::kappa;
        }
        nodes_[f].setSize(nodeIds_[f].size());
        forAll(nodeIds_[f], k) nodes_[f][k] = sk.nodes()[nodeIds_[f][k]].position;
        nodeH_[f] = scalarField(UIndirectList<scalar>(hAll, nodeIds_[f]));
        addEdgeParticles(f, hAll);
    }

    // Frame 0's control particles: at the fluid particles nearest to its
    // nodes (a fresh start), or the origins read back (a restart)
    if (origins.size() == nodes_[0].size())
    {
        origin_ = origins;
    }
    else
    {
        startAt(s, nodes_[0]);
    }
    tracks_.setSize(frames_.size() - 1);
    tracks_[0] = match(origin_, nodeH_[0], 0);
    for (label n = 1; n + 1 < frames_.size(); ++n)
    {
        tracks_[n] = match(nodes_[n], nodeH_[n], n);
    }
    move(t);
}


void Foam::controlModels::keyFrame::move(const scalar t)
{
    const Tuple2<label, scalar> iw = frames_.interval(t);
    const label n = iw.first();
    if (n + 1 >= frames_.size())
    {
        // After the last frame: hold its nodes
        x_ = nodes_.last();
        h_ = nodeH_.last();
        U_ = vectorField(x_.size(), Zero);
        return;
    }
    const List<track>& tr = tracks_[n];
    const scalar w = iw.second();
    const scalar dt = frames_.time(n + 1) - frames_.time(n);
    const bool moving = t > frames_.time(0);
    x_.setSize(tr.size());
    U_.setSize(tr.size());
    h_.setSize(tr.size());
    forAll(tr, k)
    {
        x_[k] = (1 - w)*tr[k].x0 + w*tr[k].x1;
        U_[k] = moving ? (tr[k].x1 - tr[k].x0)/dt : vector::zero;
        h_[k] = (1 - w)*tr[k].h0 + w*tr[k].h1;
    }
}


// ************************************************************************* //
