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

#include "motion.H"

void Foam::sphPasses::kick(sphFluidState& s, const scalar dt)
{
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i) s.U[i] += dt*s.a[i];
}


void Foam::sphPasses::drift
(
    sphFluidState& s,
    const patchInteractionModel& walls,
    const scalar dt
)
{
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point xNew = s.x[i] + dt*s.U[i];
        walls.constrain(s.x[i], xNew, s.U[i]);
        s.x[i] = xNew;
    }
}


void Foam::sphPasses::displace
(
    sphFluidState& s,
    const patchInteractionModel& walls,
    const vectorField& dr
)
{
    // The reflection's velocity change is discarded
    vectorField U(s.U);
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point xNew = s.x[i] + dr[i];
        walls.constrain(s.x[i], xNew, U[i]);
        s.x[i] = xNew;
    }
}
