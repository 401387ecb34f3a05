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
    Foam::sphPasses::kick, drift, displace

Description
    The motion passes of the fluid particles: kick (v += dt a), drift
    (x += dt v) and displace (x += dr, a shift), the last two corrected
    at the walls by the patch interaction (reflect: no crossing).

SourceFiles
    motion.C

\*---------------------------------------------------------------------------*/

#ifndef motion_H
#define motion_H

#include "sphFluidState.H"
#include "patchInteractionModel.H"

namespace Foam
{
namespace sphPasses
{

//- v += dt a
void kick(sphFluidState& s, const scalar dt);

//- x += dt v, through the patch interaction (reflect: U too)
void drift(sphFluidState& s, const patchInteractionModel& walls, const scalar dt);

//- x += dr, through the patch interaction (U untouched: a shift is no motion)
void displace(sphFluidState& s, const patchInteractionModel& walls, const vectorField& dr);

} // End namespace sphPasses
} // End namespace Foam

#endif
