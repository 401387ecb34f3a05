/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Function
    Foam::sphPasses::densitySum

Description
    The density pass: rho_i = sum_j m_j W(r_ij, h_ij) over the particle
    and its fluid neighbours (+ the walls' share), optionally with each
    pair's (dW/dr)/r kept in s.gradW for the force passes, and in the
    conservative variable-h form (ownH: W at h_i) also d rho_i/d h_i.

SourceFiles
    densitySum.C

\*---------------------------------------------------------------------------*/

#ifndef densitySum_H
#define densitySum_H

#include "sphFluidState.H"
#include "sphKernelTable.H"
#include <functional>

namespace Foam
{

class boundaryModel;

namespace sphPasses
{

//- Sum_j m_j W_ij into a new field, where select(i) holds (nullptr:
//  everywhere; elsewhere 0); walls: the boundary's share added; ownH: the
//  gather with h_i (grad-h), dRhodh then filled if given; pairGradients:
//  s.gradW filled per pair
tmp<scalarField> densitySum
(
    sphFluidState& s,
    const sphKernelTable& W,
    const boundaryModel& boundary,
    const bool ownH,
    const bool pairGradients,
    const bool walls,
    const std::function<bool(label)>& select = nullptr,
    scalarField* dRhodh = nullptr
);

} // End namespace sphPasses
} // End namespace Foam

#endif
