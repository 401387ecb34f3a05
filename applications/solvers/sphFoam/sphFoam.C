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
    SPH solver for free-surface flows. Reads the case's controlDict,
    constant/g and constant/<cloud>Properties, evolves the cloud with its
    pressure solver (pressureSolver: wcsph, the default, or dfsph) and the
    solver's adaptive time step (capped by maxDeltaT, adjusted to hit
    write times) and writes the cloud, optionally with its fields sampled
    on the mesh, at write times. Restarts from any written time. A step
    at or below the controlDict's minDeltaT (default 0), or not a number,
    stops the run with a FatalIOError: nothing unstable is written.

    Writes are crash-safe and checked (safeTimeWrite: a time directory is
    complete or absent; a failed write, a full disk, stops the run with
    the last complete time intact); startFrom latestTime continues from
    the latest time complete on every processor, moving later ones aside
    once the inputs are checked (incompleteLatestTimes). One run per case
    (caseLock: <case>/.sphFoam.lock). SIGTERM or SIGINT writes the current
    step's time and ends with status 0 (stopSignal). Warns once when the
    run leaves its solver's regime (WCSPH: Mach above 0.3; any:
    compression above 10 %).
    The cloud's `probes` are sampled after every step (cloudProbes).
    Runs in parallel on a decomposed case (decomposePar, then mpirun -np
    N sphFoam -parallel): each processor owns the particles in its cells
    and sees its neighbours' within reach (processorHalo).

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
        const scalar dt = min(solver->maxDeltaT(), maxDeltaT);
        if (!(dt > minDeltaT))
        {
            FatalIOErrorInFunction(runTime.controlDict())
                << "time step " << dt << " at t = " << runTime.timeName()
                << " is not above minDeltaT " << minDeltaT << ": the run has"
                << " become unstable (max(rho/rho0-1) = "
                << cloud.maxDensityError() << ", KE = "
                << cloud.kineticEnergy() << "). The last written time holds"
                << " the last good state." << exit(FatalIOError);
        }
        runTime.setDeltaT(dt);
        ++runTime;
        ++step;

        solver->step(runTime.deltaTValue());
        probes.sample();

        if (step % reportInterval == 0 || runTime.writeTime())
        {
            Info<< "Time = " << runTime.timeName()
                << "  dt = " << runTime.deltaTValue()
                << "  N = " << cloud.nParticles()
                << "  max(rho/rho0-1) = " << cloud.maxDensityError()
                << "  KE = " << cloud.kineticEnergy() << nl;
        }

        progress.update(step);

        regime.check(cloud, solver->soundSpeed(), runTime.timeName());

        // SIGTERM/SIGINT: this step is done; write it and end (the same
        // step on every processor)
        const bool stopNow = stop.requested();
        if (stopNow)
        {
            Info<< nl << stop.name() << " caught: writing time "
                << runTime.timeName() << " and stopping" << nl;
            runTime.stopAt(Time::stopAtControls::saWriteNow);
            runTime.setEndTime(runTime.value());
        }

        // Staged and checked: the time directory appears complete or not
        // at all, and a failed write stops the run
        safeTimeWrite staged(runTime, stopNow);
        if (staged.active())
        {
            staged.commit
            (
                staged.run
                ([&]{ return stopNow ? runTime.writeNow() : runTime.write(); })
            );
        }
    }

    const label nParticles = cloud.nParticles();
    Info<< nl << "Steps = " << step
        << "  particle-steps/s = "
        << scalar(nParticles)*step/max(progress.elapsed(), SMALL)
        << "  particles lost = " << cloud.nLost()
        << "  neighbour lists built = " << cloud.nListBuilds()
        << "  mass = " << cloud.totalMass() << nl;
    if (cloud.control().active())
    {
        Info<< "Control: " << cloud.controlSeconds() << " s of the wall time ("
            << 100*cloud.controlSeconds()/max(progress.elapsed(), SMALL)
            << " %)" << nl;
    }
    if (Pstream::parRun())
    {
        // What the halo costs: ghosts against owned particles, and the
        // values sent per step (refreshes and migrations excluded)
        Info<< "Parallel: " << Pstream::nProcs() << " processors, halo "
            << cloud.nHalo() << " ghosts (" << 100.0*cloud.nHalo()/max(nParticles, 1)
            << " % of the particles) at the last list build, "
            << cloud.haloBytes()/max(step, 1) << " bytes sent per step in "
            << scalar(cloud.haloExchanges())/max(step, 1) << " exchanges, "
            << cloud.nMigrated() << " particles migrated" << nl;
    }
    solver->summary(Info);
    regime.summary();
    Info<< "WallTime = " << progress.elapsed() << " s" << nl;

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}
