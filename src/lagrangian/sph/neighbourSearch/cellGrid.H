/*---------------------------------------------------------------------------*\
Class
    Foam::cellGrid

Description
    Uniform-grid neighbour search with cells half the largest kernel
    support, over a fixed box (the mesh bounds): scanning 5^d half-size
    cells tests about 30 % fewer candidates (2D) than 3^d full-size ones. build() sorts points by
    cell (a counting sort: linear in N) and returns the order; the caller
    permutes its arrays with it so that particles close in space are close
    in memory. neighbours() then finds, for each query point, every sorted
    point within kappa*(h_i + h_j)/2.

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
    //- Cells per support radius (the scan reaches this many cells out)
    static constexpr label reach_ = 2;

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

public:

    cellGrid() : n_(1) {}

    //- Set the grid over box for neighbours up to distance support; empty
    //  directions (solutionD -1) get a single cell
    void reset(const boundBox& box, const scalar support, const Vector<label>& solD);

    //- The largest neighbour distance the grid serves
    scalar support() const { return support_; }

    label nCells() const { return n_[0]*n_[1]*n_[2]; }

    //- Bin points; returns order with sorted[k] = x[order[k]]. The caller
    //  must permute x (and its other arrays) before calling neighbours()
    labelList sort(const pointField& x);

    //- Neighbours of each query point among the sorted points (distance
    //  below kappa*(hq + hs)/2), optionally excluding identical indices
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

    //- Visit the sorted indices in the cells within one support of p
    template<class Visit>
    void forEachNear(const point& p, const Visit& visit) const
    {
        const FixedList<label, 3> c = cellCoord(p);
        const label r = reach_;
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

#endif
