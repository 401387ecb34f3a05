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
    Foam::sphIntegrators::leapfrog

Description
    Kick-drift-kick leapfrog (velocity Verlet): symplectic and second order,
        v += dt/2 a;  x += dt v (walls reflect);  a = a(x, v);  v += dt/2 a.
    The acceleration at the end of a step is kept (and written) for the
    first kick of the next, so a restart continues the same trajectory.

SourceFiles
    leapfrog.C

\*---------------------------------------------------------------------------*/

#ifndef sphIntegrators_leapfrog_H
#define sphIntegrators_leapfrog_H

#include "sphIntegrator.H"

namespace Foam
{
namespace sphIntegrators
{

class leapfrog
:
    public sphIntegrator
{
public:

    TypeName("leapfrog");

    explicit leapfrog(const dictionary& dict) : sphIntegrator(dict) {}

    virtual void step(sphStepper& stepper, const scalar dt) const;

    //- The closing half kick
    virtual scalar lastKick(const scalar dt) const { return 0.5*dt; }
};

} // End namespace sphIntegrators
} // End namespace Foam

#endif
