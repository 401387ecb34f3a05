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
    Foam::cappedSolveStop

Description
    A density solve that reaches maxIterations leaves the fluid compressed
    beyond the tolerance, and the next solves start from that error: after
    more than `maxCappedSteps` (default 5) such steps in a row the run
    stops (FatalError, nothing written: the last written time is the last
    good state) and says what to change, instead of running on compressed.
    A restart counts afresh.

SourceFiles
    cappedSolveStop.C

\*---------------------------------------------------------------------------*/

#ifndef cappedSolveStop_H
#define cappedSolveStop_H

#include "dictionary.H"
#include "Time.H"

namespace Foam
{

class cappedSolveStop
{
    const word solver_;
    const label maxIterations_;
    const label maxCappedSteps_;
    label cappedInRow_;

public:

    cappedSolveStop
    (
        const dictionary& dict,
        const word& solver,
        const label maxIterations
    );

    //- After a step's density solve of `iterations` at runTime's time
    void update(const label iterations, const Time& runTime);
};

} // End namespace Foam

#endif
