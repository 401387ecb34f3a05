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

#ifdef _OPENMP
#include <omp.h>
#endif

template<class Radius, class Keep>
void Foam::cellGrid::gather
(
    const pointField& xq,
    const pointField& xs,
    const Radius& radius,
    const Keep& keep,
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
        // On the thread's own stack while it appends: the buffers' headers
        // side by side in buffers_ share a cache line, and every append
        // would bounce it between the threads (false sharing)
        DynamicList<label> buf;
        buf.transfer(buffers_[t]);
        buf.clear();

        for (label i = i0; i < i1; ++i)
        {
            const point& xi = xq[i];
            forEachNear
            (
                xi,
                radius(i),
                [&](const label j)
                {
                    if (keep(i, j, magSqr(xi - xs[j]))) buf.append(j);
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
        buffers_[t].transfer(buf);
    }
}
