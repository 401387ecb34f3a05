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

#include "sphNeighbourhood.H"
#include "boundaryModel.H"
#include "sphKernel.H"
#include "keywords.H"

Foam::sphNeighbourhood::sphNeighbourhood
(
    const fvMesh& mesh,
    const polyMesh& caseMesh
)
:
    mesh_(mesh),
    domain_(mesh.bounds()),
    periodic_(caseMesh),
    processors_(mesh, [this](const point& p) { return findCell(p); }),
    skin_(0),
    nBuilds_(0)
{}


void Foam::sphNeighbourhood::setSkin
(
    const dictionary& dict,
    const scalar skin,
    sphFluidState& s
)
{
    skin_ = keywords::getOrDefault<scalar>(dict, "neighbourSkin", skin);
    if (skin_ < 0 || skin_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "neighbourSkin " << skin_ << ": give a fraction of the"
            << " kernel support in [0, 1] (default 0.1 with wcsph, 0 with"
            << " dfsph and iisph)" << exit(FatalIOError);
    }
    s.listKappa = sphKernel::kappa*(1 + skin_);
}


Foam::scalar Foam::sphNeighbourhood::meanH(const sphFluidState& s)
{
    const label n = returnReduce(s.size(), sumOp<label>());
    return returnReduce(sum(SubList<scalar>(s.h, s.size())), sumOp<scalar>())/max(n, 1);
}


Foam::scalar Foam::sphNeighbourhood::maxH(const sphFluidState& s)
{
    return returnReduce(max(SubList<scalar>(s.h, s.size())), maxOp<scalar>());
}


void Foam::sphNeighbourhood::update
(
    sphFluidState& s,
    const boundaryModel& boundary,
    const bool force
)
{
    bool valid = !force && s.xListed.size() == s.size() && s.hListed.size() == s.size();
    if (valid)
    {
        // A pair listed within (1 + skin) kappa h_ij0 is still complete
        // while 2 max|dx| + kappa max(h - h0) <= skin kappa min(h0): the
        // pair moved at most 2 max|dx| closer and its support grew at most
        // kappa max(h - h0). Shorter h only shrinks the supports.
        const label n = s.size();
        scalar move2 = 0, grow = 0;
        scalar h0 = s.hb.size() ? min(s.hb) : VGREAT;
        #pragma omp parallel for schedule(static) reduction(max:move2, grow) reduction(min:h0)
        for (label i = 0; i < n; ++i)
        {
            move2 = max(move2, magSqr(s.x[i] - s.xListed[i]));
            grow = max(grow, s.h[i] - s.hListed[i]);
            h0 = min(h0, s.hListed[i]);
        }
        const scalar kappa = sphKernel::kappa;
        valid = 2*Foam::sqrt(move2) + kappa*grow <= skin_*kappa*h0;
    }
    // Every processor builds together: the halo's messages are collective
    if (Pstream::parRun()) reduce(valid, andOp<bool>());
    if (valid)
    {
        // The ghosts follow their particles
        s.syncGhosts();
        return;
    }

    // Particles that crossed a cyclic plane re-enter through its partner;
    // those that left this processor's cells move to their new processor
    s.dropGhosts();
    place(s);
    const label n = s.size();

    // Cells sized for the mean support: a short kernel scans few cells, a
    // long one as many as it needs (cellGrid)
    grid_.reset(domain_, s.listKappa*meanH(s), mesh_.solutionD());
    s.permute(grid_.sort(s.x));
    grid_.pairs(s.x, s.h, s.listKappa, s.fluidNbr);
    if (periodic_.active() || processors_.active())
    {
        addGhosts(s, boundary);
    }
    if (boundary.active())
    {
        boundary.findNeighbours(s);
    }
    // The particles' own (ghosts follow them)
    s.xListed = SubField<point>(s.x, n);
    s.hListed = SubField<scalar>(s.h, n);
    ++nBuilds_;
}


void Foam::sphNeighbourhood::place(sphFluidState& s)
{
    periodic_.wrap(s.x);
    processors_.migrate(s);
}


void Foam::sphNeighbourhood::addGhosts
(
    sphFluidState& s,
    const boundaryModel& boundary
)
{
    const label n = s.size();
    const scalar reach = s.listKappa*maxH(s);
    labelList source;
    vectorField shift;
    periodic_.images(SubList<point>(s.x, n), reach, source, shift);

    // Other processors' particles within reach of these (a wall model
    // that extrapolates the fluid to its particles reads farther)
    labelListList send;
    labelList recvStart;
    pointField xRecv;
    vectorField shiftRecv;
    if (processors_.active())
    {
        processors_.refer
        (
            s, source, shift, boundary.haloLayers()*reach,
            send, recvStart, xRecv, shiftRecv
        );
    }
    const label nLocal = source.size(), ng = nLocal + xRecv.size();
    if (!ng && !processors_.active()) return;

    // Ghosts in the cell order of their own grid, so the search streams
    pointField xg(ng);
    forAll(source, k) xg[k] = s.x[source[k]] + shift[k];
    forAll(xRecv, k) xg[nLocal + k] = xRecv[k];
    labelList order;
    const scalar support = s.listKappa*meanH(s);
    if (ng)
    {
        ghostGrid_.reset(boundBox(xg, false), support, mesh_.solutionD());
        order = ghostGrid_.sort(xg);
    }
    labelList ghostSource(ng), recvSlot(xRecv.size());
    vectorField ghostShift(ng);
    forAll(order, k)
    {
        const label c = order[k];
        ghostSource[k] = c < nLocal ? source[c] : -1;
        ghostShift[k] = c < nLocal ? shift[c] : shiftRecv[c - nLocal];
        if (c >= nLocal) recvSlot[c - nLocal] = k;
    }
    s.halo.set(std::move(send), std::move(recvStart), std::move(recvSlot));
    s.setGhosts(std::move(ghostSource), std::move(ghostShift));
    if (!ng) return;

    // Pairs from each particle to the ghosts, within kappa max(h_i, h_j)
    // like the fluid's own
    neighbourList toGhosts;
    ghostGrid_.neighbours
    (
        pointField(SubList<point>(s.x, n)), scalarField(SubList<scalar>(s.h, n)),
        pointField(SubList<point>(s.x, ng, n)),
        scalarField(SubList<scalar>(s.h, ng, n)),
        s.listKappa, false, toGhosts
    );
    cellGrid::append(s.fluidNbr, toGhosts, n);
}


Foam::label Foam::sphNeighbourhood::findCell(const point& p) const
{
    if (!cellTree_.valid())
    {
        treeBoundBox bb(mesh_.points());
        bb.inflate(1e-6);
        cellTree_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(true, mesh_, polyMesh::FACE_PLANES),
                bb, 8, 10, 5.0
            )
        );
    }
    const label celli = cellTree_->findInside(p);
    return celli >= 0 ? celli : mesh_.cellTree().findInside(p);
}
