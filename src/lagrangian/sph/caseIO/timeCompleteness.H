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
    Foam::timeCompleteness

Description
    Is a time directory a complete restart point? A cloud's particle files
    (positions and every field sphParticle writes) must be there, the time
    dictionary (uniform/time) too unless it is the case's first time, and
    every file under lagrangian/ and uniform/ must end with OpenFOAM's end
    divider (a file cut short by a kill or a full disk does not).
    safeTimeWrite keeps new runs complete; this guards restarts from older
    or damaged cases (incompleteLatestTimes holds startFrom latestTime to
    the latest time complete on every processor).

SourceFiles
    timeCompleteness.C

\*---------------------------------------------------------------------------*/

#ifndef timeCompleteness_H
#define timeCompleteness_H

#include "fileName.H"
#include "wordList.H"
#include "instantList.H"

namespace Foam
{

class Time;

class timeCompleteness
{
public:

    //- What the time directory lacks (missing or truncated files, relative
    //  to it); empty when it is complete
    static wordList problems
    (
        const fileName& casePath,
        const word& timeName,
        const word& cloudName,
        const bool firstTime
    );

    //- The start time must be complete: a FatalError naming what it lacks
    static void checkStart(const Time& runTime, const word& cloudName);
};

} // End namespace Foam

#endif
