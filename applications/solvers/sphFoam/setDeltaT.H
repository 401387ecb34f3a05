/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Description
    The solver's step, capped by maxDeltaT; one at or below minDeltaT (or
    not a number) stops the run: the last written time holds the last good
    state.

\*---------------------------------------------------------------------------*/

const scalar dt = min(solver->maxDeltaT(), maxDeltaT);
if (!(dt > minDeltaT))
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "time step " << dt << " at t = " << runTime.timeName()
        << " is not above minDeltaT " << minDeltaT << ": the run has"
        << " become unstable (max(rho/rho0-1) = "
        << cloud.maxDensityError() << ", KE = "
        << cloud.kineticEnergy() << "). The last written time holds"
        << " the last good state." << exit(FatalIOError);
}
runTime.setDeltaT(dt);
