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

#include "leapfrog.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphIntegrators
{
    defineTypeNameAndDebug(leapfrog, 0);
    addToRunTimeSelectionTable(sphIntegrator, leapfrog, dictionary);
}
}


void Foam::sphIntegrators::leapfrog::step(sphStepper& stepper, const scalar dt) const
{
    stepper.kick(0.5*dt);
    stepper.drift(dt);
    stepper.accelerations();
    stepper.kick(0.5*dt);
}
