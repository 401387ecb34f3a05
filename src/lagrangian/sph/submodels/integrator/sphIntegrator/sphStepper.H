/*---------------------------------------------------------------------------*\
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
