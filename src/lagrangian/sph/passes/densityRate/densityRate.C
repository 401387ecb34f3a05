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

#include "densityRate.H"
#include "boundaryModel.H"

void Foam::sphPasses::densityRate
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const boundaryModel& boundary,
    scalarField& drhodt
)
{
    const label n = s.size();
    drhodt.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            sum += s.m[j]*s.gradW[k]*((s.U[i] - s.U[j]) & (s.x[i] - s.x[j]));
        }
        drhodt[i] = sum;
    }
    if (boundary.active())
    {
        boundary.addDensityRate(s, W, drhodt);
    }
}
