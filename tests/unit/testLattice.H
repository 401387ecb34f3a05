/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Test helpers: a fluid state's neighbour lists and pair gradients
    (dW/dr)/r built as the cloud keeps them, and a 2D lattice at rest with
    them, for tests of pair sums.
\*---------------------------------------------------------------------------*/

#ifndef testLattice_H
#define testLattice_H

#include "sphFluidState.H"
#include "sphKernel.H"
#include "sphKernelTable.H"
#include "cellGrid.H"

namespace Foam
{

//- Lists and pair gradients as the cloud keeps them: (dW/dr)/r per pair
inline void buildLists(sphFluidState& s, const sphKernelTable& W, const scalar h)
{
    cellGrid grid;
    boundBox box(s.x);
    box.inflate(0.1);
    grid.reset(box, sphKernel::kappa*h, Vector<label>(1, 1, -1));
    s.permute(grid.sort(s.x));
    grid.pairs(s.x, s.h, sphKernel::kappa, s.fluidNbr);
    s.gradW.setSize(s.fluidNbr.nPairs());
    for (label i = 0; i < s.size(); ++i)
    {
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const scalar r = mag(s.x[i] - s.x[s.fluidNbr[k]]);
            s.gradW[k] = W.dWdr(r, h, h)/r;
        }
    }
}


//- A side x side 2D lattice of spacing dx at rest, masses m, lists built;
//  the density is the caller's
inline sphFluidState squareLattice
(
    const label side, const scalar dx, const scalar m, const scalar h,
    const sphKernelTable& W
)
{
    sphFluidState s;
    s.nDim = 2;
    s.setSize(side*side);
    forAll(s.x, i)
    {
        s.x[i] = point((i % side)*dx, (i/side)*dx, 0);
        s.U[i] = Zero;
        s.h[i] = h;
        s.m[i] = m;
        s.id[i] = i;
    }
    buildLists(s, W, h);
    return s;
}

} // End namespace Foam

#endif
