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
    Foam::sphPasses::pairForces

Description
    The pair-force pass: pressure and every viscosity model in one loop
    over the fluid pairs, added to a (compile-time switches keep the terms
    not selected out of it). Pressure gradient forms: monaghan (momentum-
    conserving p_i/rho_i^2 + p_j/rho_j^2), mueller2003 (Mueller et al.
    2003, (p_i + p_j)/(2 rho_i rho_j)), difference ((p_j - p_i)/(rho_i
    rho_j): no force from a uniform pressure, the projection's form, Lind
    et al. 2012); gradH the conservative variable-h
    form (Price 2012; needs s.omega). Reads s.gradW from the density pass;
    where s.L is set (gradientCorrection) the gradient term of a pair
    (pressure, artificial viscosity) takes (L_i + L_j)/2 grad W_ij.

SourceFiles
    pairForces.C

\*---------------------------------------------------------------------------*/

#ifndef pairForces_H
#define pairForces_H

#include "sphFluidState.H"
#include "sphKernelTable.H"
#include "viscousTerms.H"
#include "Enum.H"

namespace Foam
{
namespace sphPasses
{

//- Symmetric pressure-gradient forms
enum class pressureGradientForm { monaghan, mueller2003, difference };
extern const Enum<pressureGradientForm> pressureGradientNames;

//- a += the pair terms: pressure (when pressure) in the given form (gradH:
//  the conservative variable-h form instead) and the viscous terms of v,
//  whose artificial viscosity uses the sound speed c0
void pairForces
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousTerms& v,
    const scalar c0,
    const pressureGradientForm form,
    const bool gradH,
    const bool pressure,
    vectorField& a
);

} // End namespace sphPasses
} // End namespace Foam

#endif
