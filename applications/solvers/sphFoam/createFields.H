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

#include "readGravitationalAcceleration.H"
#include "keywords.H"
#include "inputScan.H"

// deltaT is the first step and maxDeltaT caps the adaptive one; both and
// minDeltaT are checked here, before the cloud is built
const dictionary& controlDict = runTime.controlDict();
const scalar deltaT0 = keywords::get<scalar>(controlDict, "deltaT");
const scalar maxDeltaT =
    keywords::getOrDefault<scalar>(controlDict, "maxDeltaT", deltaT0);

// A step at or below minDeltaT (or not a number) means the run has become
// unstable: stop with the last written time as the last good state
const scalar minDeltaT = keywords::getOrDefault<scalar>(controlDict, "minDeltaT", 0);

if (!(deltaT0 > 0) || !(maxDeltaT > 0))
{
    FatalIOErrorInFunction(controlDict)
        << (deltaT0 > 0 ? "maxDeltaT " : "deltaT ")
        << (deltaT0 > 0 ? maxDeltaT : deltaT0)
        << " must be positive: deltaT is the first step, maxDeltaT (default"
        << " deltaT) the cap on the adaptive one" << exit(FatalIOError);
}
if (!(minDeltaT >= 0) || minDeltaT >= maxDeltaT)
{
    FatalIOErrorInFunction(controlDict)
        << "minDeltaT " << minDeltaT << " must be in [0, maxDeltaT = "
        << maxDeltaT << "): a step at or below it stops the run as unstable"
        << exit(FatalIOError);
}

inputScan::file(runTime.path()/runTime.constant()/(cloudName + "Properties"));
Info<< "Constructing SPH cloud " << cloudName << nl << endl;
sphCloud cloud(cloudName, mesh, g.value());
autoPtr<pressureSolver> solver(pressureSolver::New(cloud));
solver->describe(Info);
Info<< endl;

// Every keyword given was read by a model: a misspelt or misplaced one is an
// error naming it, not a setting silently ignored. controlDict also holds
// the Time's own keywords (OpenFOAM v1912 db/Time/TimeIO.C, Time.C)
// In parallel the slaves' dictionaries come from the master's stream (all
// named IOstream): the master checks them
if (Pstream::master())
{
    keywords::check(cloud.dict());
    for
    (
        const word& key
      : {
            "application", "startFrom", "startTime", "stopAt", "endTime",
            "deltaT", "writeControl", "writeInterval", "writeFrequency",
            "purgeWrite", "writeFormat", "writePrecision", "writeCompression",
            "timeFormat", "timePrecision", "runTimeModifiable", "adjustTimeStep",
            "graphFormat", "writeVersion", "functions", "libs", "DebugSwitches",
            "InfoSwitches", "OptimisationSwitches", "DimensionSets",
            "DimensionedConstants", "profiling", "cacheTemporaryObjects"
        }
    )
    {
        keywords::markWhole(controlDict, key);
    }
    keywords::check(controlDict);
}
