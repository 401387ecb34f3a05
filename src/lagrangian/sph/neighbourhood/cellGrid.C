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

#include "cellGrid.H"


Foam::FixedList<Foam::label, 3> Foam::cellGrid::cellCoord(const point& p) const
{
    FixedList<label, 3> c;
    for (direction d = 0; d < 3; ++d)
    {
        const label i = label((p[d] - origin_[d])*invCellSize_);
        c[d] = min(max(i, label(0)), n_[d] - 1);
    }
    return c;
}


void Foam::cellGrid::reset
(
    const boundBox& box,
    const scalar support,
    const Vector<label>& solD
)
{
    support_ = support;
    cellSize_ = support/cellsPerSupport_;
    invCellSize_ = 1/cellSize_;
    origin_ = box.min();
    for (direction d = 0; d < 3; ++d)
    {
        n_[d] =
            solD[d] < 0
          ? 1
          : max(label(1), label(ceil(box.span()[d]*invCellSize_)));
    }
    cellStart_.setSize(nCells() + 1);
}


Foam::labelList Foam::cellGrid::sort(const pointField& x)
{
    const label n = x.size();
    labelList cell(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cell[i] = cellIndex(cellCoord(x[i]));
    }
    cellStart_ = Zero;
    for (label i = 0; i < n; ++i)
    {
        ++cellStart_[cell[i] + 1];
    }
    for (label c = 0; c < nCells(); ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }

    // Stable counting sort: equal cells keep their order (reproducible)
    labelList order(n);
    labelList fill(SubList<label>(cellStart_, nCells()));
    for (label i = 0; i < n; ++i)
    {
        order[fill[cell[i]]++] = i;
    }
    return order;
}


void Foam::cellGrid::neighbours
(
    const pointField& xq,
    const scalarField& hq,
    const pointField& xs,
    const scalarField& hs,
    const scalar kappa,
    const bool excludeSelf,
    neighbourList& nbr
) const
{
    const scalar hsMax = hs.size() ? max(hs) : 0;
    gather
    (
        xq, xs,
        [&](const label i) { return kappa*max(hq[i], hsMax); },
        [&](const label i, const label j, const scalar r2)
        {
            return
                r2 < sqr(kappa*max(hq[i], hs[j]))
             && !(excludeSelf && j == i);
        },
        nbr
    );
}


void Foam::cellGrid::pairs
(
    const pointField& x,
    const scalarField& h,
    const scalar kappa,
    neighbourList& nbr
) const
{
    // Each particle gathers within its own support only ...
    gather
    (
        x, x,
        [&](const label i) { return kappa*h[i]; },
        [&](const label i, const label j, const scalar r2)
        {
            return r2 < sqr(kappa*h[i]) && j != i;
        },
        nbr
    );
    const label n = x.size();
    if (n == 0 || max(h) == min(h)) return;

    // ... and gets the pairs only the longer kernel reached: i in j's list
    // but j not in i's (r_ij >= kappa h_i)
    auto missed = [&](const label i, const label j)
    {
        return magSqr(x[i] - x[j]) >= sqr(kappa*h[j]);
    };
    labelList nExtra(n, Zero);
    for (label i = 0; i < n; ++i)
    {
        for (label k = nbr.begin(i); k < nbr.end(i); ++k)
        {
            const label j = nbr[k];
            if (missed(i, j)) ++nExtra[j];
        }
    }
    if (sum(nExtra) == 0) return;

    const neighbourList gathered(nbr);
    labelList fill(n);
    nbr.offsets_[0] = 0;
    for (label i = 0; i < n; ++i)
    {
        const label nOwn = gathered.end(i) - gathered.begin(i);
        fill[i] = nbr.offsets_[i] + nOwn;
        nbr.offsets_[i + 1] = fill[i] + nExtra[i];
    }
    nbr.index_.setSize(nbr.offsets_[n]);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        std::copy
        (
            gathered.index().cbegin() + gathered.begin(i),
            gathered.index().cbegin() + gathered.end(i),
            nbr.index_.begin() + nbr.offsets_[i]
        );
    }
    // Serial, so the lists come out in the same order every run
    for (label i = 0; i < n; ++i)
    {
        for (label k = gathered.begin(i); k < gathered.end(i); ++k)
        {
            const label j = gathered[k];
            if (missed(i, j)) nbr.index_[fill[j]++] = i;
        }
    }
}


void Foam::cellGrid::append
(
    neighbourList& nbr,
    const neighbourList& extra,
    const label offset
)
{
    const label n = nbr.size();
    const neighbourList own(nbr);
    nbr.offsets_[0] = 0;
    for (label i = 0; i < n; ++i)
    {
        nbr.offsets_[i + 1] =
            nbr.offsets_[i] + (own.end(i) - own.begin(i))
          + (extra.end(i) - extra.begin(i));
    }
    nbr.index_.setSize(nbr.offsets_[n]);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        label k = nbr.offsets_[i];
        for (label l = own.begin(i); l < own.end(i); ++l) nbr.index_[k++] = own[l];
        for (label l = extra.begin(i); l < extra.end(i); ++l) nbr.index_[k++] = extra[l] + offset;
    }
}
