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
    Foam::sphPasses::densityRate

Description
    The continuity equation's rate, d rho_i/dt = sum_j m_j v_ij . grad W_ij
    (+ the walls' share), on the current lists and the density pass's
    pair gradients; the ghosts must be current.

SourceFiles
    densityRate.C

\*---------------------------------------------------------------------------*/

#ifndef densityRate_H
#define densityRate_H

#include "sphFluidState.H"
#include "sphKernelTable.H"

namespace Foam
{

class boundaryModel;

namespace sphPasses
{

void densityRate
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const boundaryModel& boundary,
    scalarField& drhodt
);

} // End namespace sphPasses
} // End namespace Foam

#endif
