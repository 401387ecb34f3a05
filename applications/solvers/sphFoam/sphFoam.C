/*---------------------------------------------------------------------------*\
Application
    sphFoam

Description
    Weakly compressible SPH solver for free-surface flows. Reads the case's
    controlDict, constant/g and constant/<cloud>Properties, evolves the
    cloud with an adaptive time step (capped by maxDeltaT, adjusted to hit
    write times) and writes the cloud, optionally with its fields sampled
    on the mesh, at write times. Restarts from any written time. A step
    at or below the controlDict's minDeltaT (default 0), or not a number,
    stops the run with a FatalIOError: nothing unstable is written.

Usage
    sphFoam [-cloud name]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphCloud.H"
#include "clockValue.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Weakly compressible SPH solver (cloud of sphParticles)"
    );
    argList::addOption("cloud", "name", "cloud name (default: sph)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    const clockValue wallStart(true);
    const scalar tStart = runTime.value();
    const scalar tEnd = runTime.endTime().value();
    scalar lastProgress = 0;
    label step = 0;

    Info<< "Starting time loop" << nl << endl;

    while (runTime.run())
    {
        const scalar dt = min(cloud.maxDeltaT(), maxDeltaT);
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

        cloud.evolve(runTime.deltaTValue());

        if (step % reportInterval == 0 || runTime.writeTime())
        {
            Info<< "Time = " << runTime.timeName()
                << "  dt = " << runTime.deltaTValue()
                << "  N = " << cloud.state().size()
                << "  max(rho/rho0-1) = " << cloud.maxDensityError()
                << "  KE = " << cloud.kineticEnergy() << nl;
        }

        // Progress with ETA at write times and every ~10 s of wall time
        const scalar wall = wallStart.elapsed();
        if (runTime.writeTime() || wall - lastProgress > 10)
        {
            lastProgress = wall;
            const scalar done = (runTime.value() - tStart)/(tEnd - tStart);
            Info<< "Progress " << label(100*done) << " %  step " << step
                << "  elapsed " << label(wall) << " s  ETA "
                << label(done > 0 ? wall*(1 - done)/done : 0) << " s" << nl;
        }

        runTime.write();
    }

    Info<< nl << "Steps = " << step
        << "  particle-steps/s = "
        << cloud.state().size()*step/max(scalar(wallStart.elapsed()), SMALL)
        << "  particles lost = " << cloud.nLost()
        << "  neighbour lists built = " << cloud.nListBuilds()
        << "  mass = " << cloud.totalMass() << nl;
    if (cloud.control().active())
    {
        Info<< "Control: " << cloud.controlSeconds() << " s of the wall time ("
            << 100*cloud.controlSeconds()/max(scalar(wallStart.elapsed()), SMALL)
            << " %)" << nl;
    }
    Info<< "WallTime = " << scalar(wallStart.elapsed()) << " s" << nl;

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}
