/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::cellGrid

Description
    Uniform-grid neighbour search over a fixed box (the mesh bounds) for
    particles whose support radii differ. A pair (i, j) is a neighbour pair
    when r_ij < kappa max(h_i, h_j): the reach of the larger kernel, which
    both symmetrisations need (meanKernel's sum is non-zero out to it).

    The cells are half a typical support (reset()); each query scans as
    many cells as its own radius needs, so a particle with a short kernel
    does not pay for the longest one. pairs() finds the pairs of one set by
    gathering each particle's neighbours within its own kappa h_i, then
    adding the transposed pairs the shorter side missed (skipped when all h
    are equal). neighbours() serves query points against another set (the
    walls) with radius kappa max(h_i, max h_s).

    sort() orders points by cell (a stable counting sort: linear in N); the
    caller permutes its arrays with the order so that particles close in
    space are close in memory.

SourceFiles
    cellGrid.C

\*---------------------------------------------------------------------------*/

#ifndef cellGrid_H
#define cellGrid_H

#include "boundBox.H"
#include "pointField.H"
#include "scalarField.H"
#include "neighbourList.H"

namespace Foam
{

class cellGrid
{
    //- Cells per typical support radius
    static constexpr label cellsPerSupport_ = 2;

    point origin_;
    scalar support_ = 0;
    scalar cellSize_ = 1;
    scalar invCellSize_ = 1;
    FixedList<label, 3> n_;
    labelList cellStart_;

    //- Per-thread neighbour buffers, reused from call to call
    mutable List<DynamicList<label>> buffers_;

    FixedList<label, 3> cellCoord(const point& p) const;

    //- The cell along d that holds coordinate x (clamped, as cellCoord)
    label cellOf(const direction d, const scalar x) const
    {
        const scalar s = std::floor((x - origin_[d])*invCellSize_);
        return s <= 0 ? 0 : s >= n_[d] - 1 ? n_[d] - 1 : label(s);
    }

    //- Distance along d from p to cell k's slab (0 within it). The edge
    //  cells also hold the points clamped into them: they reach to infinity
    scalar gap(const point& p, const direction d, const label k) const
    {
        const scalar lo = origin_[d] + k*cellSize_;
        if (k > 0 && p[d] < lo) return lo - p[d];
        if (k < n_[d] - 1 && p[d] > lo + cellSize_) return p[d] - lo - cellSize_;
        return 0;
    }

    label cellIndex(const FixedList<label, 3>& c) const
    {
        return c[0] + n_[0]*(c[1] + n_[1]*c[2]);
    }

    //- For each query i, the sorted points j within radius(i) for which
    //  keep(i, j, r2) holds, in parallel blocks of equal pair counts
    template<class Radius, class Keep>
    void gather
    (
        const pointField& xq,
        const pointField& xs,
        const Radius& radius,
        const Keep& keep,
        neighbourList& nbr
    ) const;

public:

    cellGrid() : n_(1) {}

    //- Set the grid over box with cells half of support (a typical
    //  neighbour distance); empty directions (solutionD -1) get one cell
    void reset(const boundBox& box, const scalar support, const Vector<label>& solD);

    //- The support the cells were sized for
    scalar support() const { return support_; }

    label nCells() const { return n_[0]*n_[1]*n_[2]; }

    //- Bin points; returns order with sorted[k] = x[order[k]]. The caller
    //  must permute x (and its other arrays) before searching
    labelList sort(const pointField& x);

    //- Neighbour pairs among the sorted points themselves (self excluded):
    //  j is listed for i, and i for j, when r_ij < kappa max(h_i, h_j)
    void pairs
    (
        const pointField& x,
        const scalarField& h,
        const scalar kappa,
        neighbourList& nbr
    ) const;

    //- Neighbours of each query point among the sorted points: distance
    //  below kappa max(hq, hs), optionally excluding identical indices
    void neighbours
    (
        const pointField& xq,
        const scalarField& hq,
        const pointField& xs,
        const scalarField& hs,
        const scalar kappa,
        const bool excludeSelf,
        neighbourList& nbr
    ) const;

    //- Each of nbr's lists followed by extra's, its indices plus offset
    //  (extra: one list per nbr list)
    static void append
    (
        neighbourList& nbr,
        const neighbourList& extra,
        const label offset
    );

    //- Visit the sorted indices in the cells that reach within radius of
    //  p: rows farther than radius are skipped and each row is cut to the
    //  ball's chord, so the scan is a ball of cells, not a cube (half the
    //  cells in 3D). The callers' radius covers any motion since sort()
    template<class Visit>
    void forEachNear(const point& p, const scalar radius, const Visit& visit) const
    {
        const scalar r2 = radius*radius;
        const label z0 = cellOf(2, p[2] - radius), z1 = cellOf(2, p[2] + radius);
        const label y0 = cellOf(1, p[1] - radius), y1 = cellOf(1, p[1] + radius);
        for (label z = z0; z <= z1; ++z)
        {
            const scalar rz2 = r2 - sqr(gap(p, 2, z));
            if (rz2 < 0) continue;
            for (label y = y0; y <= y1; ++y)
            {
                const scalar ry2 = rz2 - sqr(gap(p, 1, y));
                if (ry2 < 0) continue;
                const scalar chord = std::sqrt(ry2);
                // Cells x0..x1 of one row are contiguous in the sorted order
                const label row = n_[0]*(y + n_[1]*z);
                const label kEnd = cellStart_[row + cellOf(0, p[0] + chord) + 1];
                for (label k = cellStart_[row + cellOf(0, p[0] - chord)]; k < kEnd; ++k)
                {
                    visit(k);
                }
            }
        }
    }
};

} // End namespace Foam

#ifdef NoRepository
    #include "cellGridTemplates.C"
#endif

#endif
