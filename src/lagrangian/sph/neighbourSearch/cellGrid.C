#include "cellGrid.H"

#ifdef _OPENMP
#include <omp.h>
#endif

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
    cellSize_ = support/reach_;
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
    const label n = xq.size();

    label nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif

    // Each thread fills its own contiguous block of particles into its own
    // buffer (kept between calls: no allocation per step), then copies it
    // to its place in the merged list
    buffers_.setSize(nThreads);
    labelList shift(nThreads + 1, Zero);

    // Thread blocks of equal work, not equal particle count: split where
    // the previous call's pair count (particles barely move between calls)
    // reaches t/nThreads of its total
    labelList split(nThreads + 1);
    const bool balance =
        nbr.offsets_.size() == n + 1 && n > 0 && nbr.offsets_[n] > 0;
    for (label t = 0; t <= nThreads; ++t)
    {
        split[t] =
            balance
          ? label
            (
                std::lower_bound
                (
                    nbr.offsets_.cbegin(), nbr.offsets_.cend(),
                    (nbr.offsets_[n]*scalar(t))/nThreads
                ) - nbr.offsets_.cbegin()
            )
          : (n*t)/nThreads;
    }
    split[0] = 0;
    split[nThreads] = n;

    nbr.offsets_.setSize(n + 1);
    nbr.offsets_[0] = 0;

    #pragma omp parallel num_threads(nThreads)
    {
        label t = 0;
        #ifdef _OPENMP
        t = omp_get_thread_num();
        #endif
        const label i0 = min(split[t], n), i1 = min(split[t + 1], n);
        DynamicList<label>& buf = buffers_[t];
        buf.clear();

        for (label i = i0; i < i1; ++i)
        {
            const point& xi = xq[i];
            const scalar hi = hq[i];
            forEachNear
            (
                xi,
                [&](const label j)
                {
                    const scalar rc = 0.5*kappa*(hi + hs[j]);
                    if (magSqr(xi - xs[j]) < rc*rc && !(excludeSelf && j == i))
                    {
                        buf.append(j);
                    }
                }
            );
            nbr.offsets_[i + 1] = buf.size();
        }
        shift[t + 1] = buf.size();

        #pragma omp barrier
        #pragma omp single
        {
            for (label k = 0; k < nThreads; ++k) shift[k + 1] += shift[k];
            nbr.index_.setSize(shift[nThreads]);
        }

        for (label i = i0; i < i1; ++i) nbr.offsets_[i + 1] += shift[t];
        std::copy(buf.begin(), buf.end(), nbr.index_.begin() + shift[t]);
    }
}
