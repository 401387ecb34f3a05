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

#include "densitySum.H"
#include "boundaryModel.H"

namespace
{

using namespace Foam;

// Compile-time forms keep the plain sum as lean as it can be
template<bool Own, bool Derivative>
tmp<scalarField> gather
(
    sphFluidState& s,
    const sphKernelTable& W,
    const boundaryModel& boundary,
    const bool pairGradients,
    const bool walls,
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    const label n = s.size();
    if (pairGradients) s.gradW.setSize(s.fluidNbr.nPairs());
    DynamicList<scalar>& gradW = s.gradW;
    if (Derivative) dRhodh->setSize(n, Zero);

    tmp<scalarField> trho(new scalarField(s.size(), Zero));
    scalarField& rho = trho.ref();
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        if (select && !select(i)) continue;
        const scalar hi = s.h[i];
        scalar sum = s.m[i]*W.W(0, hi);
        scalar dsum = Derivative ? s.m[i]*W.dWdh(0, hi) : 0;
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const scalar r = mag(s.x[i] - s.x[j]);
            const scalar hj = Own ? hi : s.h[j];
            sum += s.m[j]*W.W(r, hi, hj);
            if (Derivative) dsum += s.m[j]*W.dWdh(r, hi);
            if (pairGradients)
            {
                gradW[k] = r > VSMALL ? W.dWdr(r, hi, hj)/r : 0;
            }
        }
        rho[i] = sum;
        if (Derivative) (*dRhodh)[i] = dsum;
    }
    if (walls && boundary.active())
    {
        boundary.addDensity(s, W, rho);
    }
    return trho;
}

} // End anonymous namespace


Foam::tmp<Foam::scalarField> Foam::sphPasses::densitySum
(
    sphFluidState& s,
    const sphKernelTable& W,
    const boundaryModel& boundary,
    const bool ownH,
    const bool pairGradients,
    const bool walls,
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    if (ownH)
    {
        return
            dRhodh
          ? gather<true, true>(s, W, boundary, pairGradients, walls, select, dRhodh)
          : gather<true, false>(s, W, boundary, pairGradients, walls, select, dRhodh);
    }
    return gather<false, false>(s, W, boundary, pairGradients, walls, select, dRhodh);
}
