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
    The step's line every reportInterval steps and at write times.

\*---------------------------------------------------------------------------*/

if (step % reportInterval == 0 || runTime.writeTime())
{
    Info<< "Time = " << runTime.timeName()
        << "  dt = " << runTime.deltaTValue()
        << "  N = " << cloud.nParticles()
        << "  max(rho/rho0-1) = " << cloud.maxDensityError()
        << "  KE = " << cloud.kineticEnergy() << nl;
}
