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
#include "progressLine.H"
#include "safeTimeWrite.H"
#include "timeCompleteness.H"
#include "incompleteLatestTimes.H"
#include "caseLock.H"
#include "stopSignal.H"
#include "regimeMonitor.H"
#include "cloudProbes.H"
#include "IFstream.H"
#include "inputScan.H"
#include "keywords.H"
#include "controlModel.H"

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
    progressLine progress(runTime);
    label step = 0;

    Info<< "Starting time loop" << nl << endl;

    while (runTime.run())
    {
        #include "setDeltaT.H"
        ++runTime;
        ++step;

        solver->step(runTime.deltaTValue());
        probes.sample();

        #include "report.H"
        progress.update(step);
        regime.check(cloud, solver->soundSpeed(), runTime.timeName());

        #include "write.H"
    }

    #include "summary.H"
    runTime.printExecutionTime(Info);
    Info<< "End\n" << endl;

    return 0;
}
