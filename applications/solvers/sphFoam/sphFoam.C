/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Application
    sphFoam

Description
    SPH solver for free-surface flows: the cloud constant/<cloud>Properties
    describes, stepped by its pressure solver (wcsph, dfsph, iisph) with
    the solver's adaptive step, written at write times (crash-safe, one run
    per case, SIGTERM/SIGINT write and stop), restartable from any written
    time, serial or decomposed (mpirun -np N sphFoam -parallel). See
    src/lagrangian/sph/README.md.

Usage
    sphFoam [-cloud name] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphCloud.H"
#include "pressureSolver.H"
#include "safeTimeWrite.H"
#include "timeCompleteness.H"
#include "incompleteLatestTimes.H"
#include "caseLock.H"
#include "stopSignal.H"
#include "cloudFunctionList.H"
#include "IFstream.H"
#include "inputScan.H"
#include "keywords.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "SPH solver (cloud of sphParticles, pressure solver from the cloud's"
        " properties)"
    );
    argList::addOption("cloud", "name", "cloud name (default: sph)");
    #include "setRootCase.H"

    const word cloudName(args.getOrDefault<word>("cloud", "sph"));
    // Duplicates and numbers beyond any range refused before the Time
    // parses the file (1e999 would raise SIGFPE there)
    inputScan::file(args.rootPath()/args.globalCaseName()/"system"/"controlDict");
    #include "checkControlDict.H"

    #include "startTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    // The inputs are good: now the case may change. A write killed
    // half-way is discarded, incomplete latest times moved aside
    safeTimeWrite::discardUnfinished(args.path());
    if (incomplete.valid()) incomplete->moveAside();
    cloud.functions().open();

    Info<< "Starting time loop" << nl << endl;

    while (runTime.run())
    {
        #include "setDeltaT.H"
        ++runTime;

        solver->step(runTime.deltaTValue());
        cloud.functions().postStep(*solver);

        #include "write.H"
    }

    solver->summary(Info);
    cloud.functions().summary(*solver);
    runTime.printExecutionTime(Info);
    Info<< "End\n" << endl;

    return 0;
}
