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

#include "processorHalo.H"
#include "PstreamBuffers.H"
#include "SubField.H"

namespace
{

using namespace Foam;

// Squared distance from p to a box (0 inside)
scalar distSqr(const boundBox& bb, const point& p)
{
    scalar d2 = 0;
    for (direction d = 0; d < 3; ++d)
    {
        d2 += sqr(max(max(bb.min()[d] - p[d], p[d] - bb.max()[d]), scalar(0)));
    }
    return d2;
}

// Every processor's box
List<boundBox> allBoxes(const boundBox& mine)
{
    List<boundBox> boxes(Pstream::nProcs());
    boxes[Pstream::myProcNo()] = mine;
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    return boxes;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorHalo::processorHalo
(
    const polyMesh& mesh,
    const std::function<label(const point&)>& findCell
)
:
    mesh_(mesh),
    findCell_(findCell),
    nMigrated_(0)
{
    if (!active()) return;
    boundBox bb(mesh.points(), false);
    bb.inflate(1e-6);
    meshBoxes_ = allBoxes(bb);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::processorHalo::migrate(sphFluidState& s)
{
    if (!active()) return;
    const label n = s.size();
    const label me = Pstream::myProcNo(), nProcs = Pstream::nProcs();
    s.cell.setSize(n, -1);

    // Still in its cell (a few face planes), else searched; the search
    // structure is built before the threads share it
    if (n) findCell_(s.x[0]);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const label c = s.cell[i];
        if (c < 0 || !mesh_.pointInCell(s.x[i], c, polyMesh::FACE_PLANES))
        {
            s.cell[i] = findCell_(s.x[i]);
        }
    }
    DynamicList<label> leaving;
    for (label i = 0; i < n; ++i)
    {
        if (s.cell[i] < 0) leaving.append(i);
    }

    // 1. Each leaver's position to the processors whose box holds it
    labelListList asked(nProcs);
    {
        List<DynamicList<label>> a(nProcs);
        forAll(leaving, l)
        {
            for (label proci = 0; proci < nProcs; ++proci)
            {
                if (proci != me && meshBoxes_[proci].contains(s.x[leaving[l]]))
                {
                    a[proci].append(l);
                }
            }
        }
        forAll(a, proci) asked[proci].transfer(a[proci]);
    }
    labelList sizes;
    PstreamBuffers question(Pstream::commsTypes::nonBlocking);
    forAll(asked, proci)
    {
        if (asked[proci].empty()) continue;
        UOPstream os(proci, question);
        os << pointField(UIndirectList<point>(s.x, labelList(UIndirectList<label>(leaving, asked[proci]))));
    }
    question.finishedSends(sizes);

    // 2. The answer: the cell here that holds it (-1: none)
    PstreamBuffers answer(Pstream::commsTypes::nonBlocking);
    forAll(sizes, proci)
    {
        if (!sizes[proci]) continue;
        UIPstream is(proci, question);
        const pointField x(is);
        labelList c(x.size());
        forAll(x, k) c[k] = findCell_(x[k]);
        UOPstream os(proci, answer);
        os << c;
    }
    answer.finishedSends(sizes);

    // The lowest processor that holds it takes it
    labelList dest(leaving.size(), -1), destCell(leaving.size(), -1);
    forAll(sizes, proci)
    {
        if (!sizes[proci]) continue;
        UIPstream is(proci, answer);
        const labelList c(is);
        forAll(c, k)
        {
            const label l = asked[proci][k];
            if (c[k] >= 0 && dest[l] < 0)
            {
                dest[l] = proci;
                destCell[l] = c[k];
            }
        }
    }

    // 3. Every field of each leaver to its new processor
    List<DynamicList<label>> go(nProcs);
    boolList gone(n, false);
    forAll(leaving, l)
    {
        if (dest[l] < 0) continue;
        go[dest[l]].append(leaving[l]);
        s.cell[leaving[l]] = destCell[l];
        gone[leaving[l]] = true;
        ++nMigrated_;
    }
    PstreamBuffers move(Pstream::commsTypes::nonBlocking);
    forAll(go, proci)
    {
        if (go[proci].empty()) continue;
        UOPstream os(proci, move);
        s.forEachField
        (
            [&](auto& f)
            {
                using T = typename std::decay<decltype(f)>::type::value_type;
                if (f.size() >= n) os << List<T>(UIndirectList<T>(f, go[proci]));
                else os << List<T>();
            }
        );
    }
    move.finishedSends(sizes);

    // Keep the rest in order, then append the arrivals
    labelList keep(n);
    label nKeep = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!gone[i]) keep[nKeep++] = i;
    }
    keep.setSize(nKeep);
    s.forEachField
    (
        [&](auto& f)
        {
            using Field = typename std::decay<decltype(f)>::type;
            if (f.size() >= n) f = Field(UIndirectList<typename Field::value_type>(f, keep));
        }
    );
    label nNew = nKeep;
    forAll(sizes, proci)
    {
        if (!sizes[proci]) continue;
        UIPstream is(proci, move);
        label nIn = -1;
        s.forEachField
        (
            [&](auto& f)
            {
                using T = typename std::decay<decltype(f)>::type::value_type;
                List<T> v(is);
                if (v.empty()) return;
                nIn = v.size();
                const label start = f.size();
                f.setSize(start + v.size());
                forAll(v, k) f[start + k] = v[k];
            }
        );
        if (nIn > 0) nNew += nIn;
    }
    s.nFluid = nNew;
    s.xListed.clear();
    s.hListed.clear();
}


void Foam::processorHalo::refer
(
    const sphFluidState& s,
    const labelList& imageSource,
    const vectorField& imageShift,
    const scalar reach,
    labelListList& send,
    labelList& recvStart,
    pointField& xRecv,
    vectorField& shiftRecv
) const
{
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    const label n = s.size();
    const SubList<point> x(s.x, n);
    boundBox mine(x, false);
    const List<boundBox> boxes(allBoxes(mine));
    const scalar r2 = sqr(reach);

    // Candidates: each particle unshifted, then the periodic images
    send.setSize(nProcs);
    List<vectorField> shifts(nProcs);
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        send[proci].clear();
        if (proci == me || !boxes[proci].valid() || !n) continue;
        DynamicList<label> to;
        DynamicList<vector> by;
        boundBox near(boxes[proci]);
        near.inflate(0);
        near.min() -= vector::one*reach;
        near.max() += vector::one*reach;
        if (near.overlaps(mine))
        {
            for (label i = 0; i < n; ++i)
            {
                if (distSqr(boxes[proci], x[i]) < r2)
                {
                    to.append(i);
                    by.append(Zero);
                }
            }
        }
        forAll(imageSource, k)
        {
            if (distSqr(boxes[proci], x[imageSource[k]] + imageShift[k]) < r2)
            {
                to.append(imageSource[k]);
                by.append(imageShift[k]);
            }
        }
        if (to.empty()) continue;
        send[proci].transfer(to);
        UOPstream os(proci, buffers);
        pointField xs(UIndirectList<point>(s.x, send[proci]));
        xs += by;
        os << xs << vectorField(by);
    }
    labelList sizes;
    buffers.finishedSends(sizes);

    recvStart.setSize(nProcs + 1);
    DynamicList<point> xr;
    DynamicList<vector> sr;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        recvStart[proci] = xr.size();
        if (!sizes[proci]) continue;
        UIPstream is(proci, buffers);
        const pointField xp(is);
        const vectorField sp(is);
        xr.append(xp);
        sr.append(sp);
    }
    recvStart[nProcs] = xr.size();
    xRecv.transfer(xr);
    shiftRecv = vectorField(std::move(sr));
}


// ************************************************************************* //
