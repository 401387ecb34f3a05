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
    Foam::pressureSolver

Description
    Base class of the pressure solvers, selected by
    `pressureSolver { type wcsph|dfsph|iisph; ... }` in constant/<cloud>Properties
    (no entry: wcsph, today's weakly compressible method). A solver owns
    the order of a step and its time-step limit; the cloud (sphCloud)
    keeps the state, neighbours, walls and the other families and offers
    the passes a step is made of: neighbours and density, the non-pressure
    accelerations, the pressure accelerations, kick, drift, and the end of
    a step (velocity constraint, damping, storing the particles).

    The application makes the solver for its cloud and calls
    maxDeltaT() and step(dt); the cloud does not know its solver.

SourceFiles
    pressureSolver.C

\*---------------------------------------------------------------------------*/

#ifndef pressureSolver_H
#define pressureSolver_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class sphCloud;

class pressureSolver
{
protected:

    sphCloud& cloud_;

public:

    TypeName("pressureSolver");

    declareRunTimeSelectionTable
    (
        autoPtr,
        pressureSolver,
        dictionary,
        (const dictionary& dict, sphCloud& cloud),
        (dict, cloud)
    );

    pressureSolver(const dictionary&, sphCloud& cloud) : cloud_(cloud) {}

    //- The cloud's `pressureSolver` (default { type wcsph; })
    static autoPtr<pressureSolver> New(sphCloud& cloud);

    virtual ~pressureSolver() = default;

    //- Accelerations at a fresh start, or the lists a restart needs
    virtual void start() = 0;

    //- Largest stable step for the current state
    virtual scalar maxDeltaT() const = 0;

    //- Advance the cloud by dt (the cloud's time is already t + dt)
    virtual void step(const scalar dt) = 0;

    //- The sound speed a Mach number refers to (0: incompressible)
    virtual scalar soundSpeed() const = 0;

    //- One line on the solver for the log
    virtual void describe(Ostream& os) const = 0;

    //- The end-of-run summary (iterations, errors); nothing by default
    virtual void summary(Ostream& os) const {}
};

} // End namespace Foam

#endif
