/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::sphStepper

Description
    What a time integrator drives: the kick v += dt a, the drift x += dt v
    and the accelerations at the current state. The weakly compressible
    pressure solver implements it on its cloud, so an integrator knows
    neither the cloud nor the solver.

\*---------------------------------------------------------------------------*/

#ifndef sphStepper_H
#define sphStepper_H

#include "scalar.H"

namespace Foam
{

class sphStepper
{
public:

    virtual ~sphStepper() = default;

    virtual void kick(const scalar dt) = 0;
    virtual void drift(const scalar dt) = 0;
    virtual void accelerations() = 0;
};

} // End namespace Foam

#endif
