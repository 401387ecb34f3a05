/*---------------------------------------------------------------------------*\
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

    //- Cells a query of the given radius must scan on each side (a radius
    //  of exactly n cells, as the support the grid was sized for, is n
    //  even after rounding: not n + 1, which would scan 7^d for 5^d cells)
    label reach(const scalar radius) const
    {
        return max(label(1), label(std::ceil(radius*invCellSize_*(1 - 1e-9))));
    }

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

    //- Visit the sorted indices in the cells within r cells of p
    template<class Visit>
    void forEachNear(const point& p, const label r, const Visit& visit) const
    {
        const FixedList<label, 3> c = cellCoord(p);
        const label z0 = max(c[2] - r, 0), z1 = min(c[2] + r, n_[2] - 1);
        const label y0 = max(c[1] - r, 0), y1 = min(c[1] + r, n_[1] - 1);
        const label x0 = max(c[0] - r, 0), x1 = min(c[0] + r, n_[0] - 1);
        for (label z = z0; z <= z1; ++z)
        {
            for (label y = y0; y <= y1; ++y)
            {
                // Cells x0..x1 of one row are contiguous in the sorted order
                const label row = n_[0]*(y + n_[1]*z);
                const label kEnd = cellStart_[row + x1 + 1];
                for (label k = cellStart_[row + x0]; k < kEnd; ++k)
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
