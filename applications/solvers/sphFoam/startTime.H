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
    The run's start, before the mesh: one run per case (caseLock), SIGTERM
    and SIGINT caught (stopSignal), startFrom latestTime's incomplete
    times held out of the Time's way, the Time, and the start time's exact
    value from uniform/time.

\*---------------------------------------------------------------------------*/

// One run per case (before anything in it is touched); SIGTERM and
// SIGINT from here on end the run with a last write
caseLock lock(args.rootPath()/args.globalCaseName());
stopSignal stop;

// startFrom latestTime: the latest time complete on every processor.
// Later ones are held out of the Time's way while it picks its start,
// put back, and moved aside only once the inputs are checked
const fileName controlDictFile
(
    args.rootPath()/args.globalCaseName()/"system"/"controlDict"
);
autoPtr<incompleteLatestTimes> incomplete;
if
(
    isFile(controlDictFile)
 && dictionary(IFstream(controlDictFile)())
   .getOrDefault<word>("startFrom", "") == "latestTime"
)
{
    incomplete.reset(new incompleteLatestTimes(args.path(), cloudName));
    incomplete->hide();
}

#include "createTime.H"
if (incomplete.valid()) incomplete->restore();
timeCompleteness::checkStart(runTime, cloudName);
{
    // The Time takes its value from the directory's name (timePrecision
    // digits); the time dictionary has it to writePrecision: continue
    // from that, so a restart steps through the same times
    IOdictionary timeDict
    (
        IOobject
        (
            "time", runTime.timeName(), "uniform", runTime,
            IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        )
    );
    scalar value = 0;
    if
    (
        timeDict.readIfPresent("value", value)
     && Time::timeName(runTime.timeToUserTime(value)) == runTime.timeName()
    )
    {
        runTime.setTime(value, runTime.timeIndex());
    }
}
