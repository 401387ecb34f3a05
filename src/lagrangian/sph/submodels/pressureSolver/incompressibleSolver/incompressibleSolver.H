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
    Foam::incompressibleSolver

Description
    What the incompressible pressure solvers (implicitSolver's dfsph and
    iisph, isph) share: summation density and the monaghan pressure
    gradient (FatalIOError for WCSPH's other forms), a non-conservative
    smoothing length, no neighbour skin, and the flow CFL step (stepLimits)
    whose speed is at least referenceSpeed, by default sqrt(2 |g| H) with H
    the mesh's height along g: the first steps of a fluid at rest are not
    longer than its solve can follow. `maxCompression` (default 0: off)
    shortens the step in proportion where max(rho/rho0 - 1) is above it,
    for impacts; off by default because a step shorter than the flow's
    makes the solves' pressure noisier (tutorials/damBreak/README.md).
    `c0` only for artificial viscosity.

SourceFiles
    incompressibleSolver.C

\*---------------------------------------------------------------------------*/

#ifndef incompressibleSolver_H
#define incompressibleSolver_H

#include "pressureSolver.H"
#include "stepLimits.H"

namespace Foam
{

class incompressibleSolver
:
    public pressureSolver
{
protected:

    //- The model's name (messages)
    const word name_;

    const stepLimits limits_;

    //- The flow CFL's speed floor
    scalar referenceSpeed_;

    //- Compression above which the step shrinks in proportion (0: off)
    const scalar maxCompression_;

public:

    incompressibleSolver
    (
        const word& name,
        const dictionary& dict,
        sphCloud& cloud
    );

    virtual scalar maxDeltaT() const;
    virtual scalar soundSpeed() const { return 0; }

    //- ", CFL .. (speed at least referenceSpeed ..), neighbourSkin .."
    void describeStep(Ostream& os) const;
};

} // End namespace Foam

#endif
