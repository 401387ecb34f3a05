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

#include "cappedSolveStop.H"
#include "keywords.H"

Foam::cappedSolveStop::cappedSolveStop
(
    const dictionary& dict,
    const word& solver,
    const label maxIterations
)
:
    solver_(solver),
    maxIterations_(maxIterations),
    maxCappedSteps_(keywords::getOrDefault<label>(dict, "maxCappedSteps", 5)),
    cappedInRow_(0)
{
    if (maxCappedSteps_ < 1 || maxCappedSteps_ > 100000)
    {
        FatalIOErrorInFunction(dict)
            << "maxCappedSteps " << maxCappedSteps_ << " must be in [1, 100000]"
            << " (default 5: steps in a row whose density solve reached"
            << " maxIterations before the run stops)" << exit(FatalIOError);
    }
}


void Foam::cappedSolveStop::update(const label iterations, const Time& runTime)
{
    if (iterations < maxIterations_)
    {
        cappedInRow_ = 0;
        return;
    }
    if (++cappedInRow_ <= maxCappedSteps_) return;
    FatalErrorInFunction
        << solver_ << ": the density solve reached maxIterations "
        << maxIterations_ << " in " << cappedInRow_ << " steps in a row (t = "
        << runTime.timeName() << "): the fluid is compressing beyond the"
        << " tolerance. The last written time holds the last good state."
        << " A smaller maxDeltaT or CFL (a finer lattice needs a smaller step"
        << " for the same iterations), or a larger maxIterations, keeps the"
        << " solve within its cap; maxCappedSteps (now " << maxCappedSteps_
        << ") sets how many capped steps in a row are allowed"
        << exit(FatalError);
}


// ************************************************************************* //
