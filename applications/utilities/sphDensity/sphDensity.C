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
    sphDensity

Description
    The SPH density estimate of a cloud as it stands, for static accuracy
    studies: builds the cloud (smoothing-length model included, so adaptive
    models adapt), times `repeats` full evaluations (neighbour lists,
    smoothing lengths, density), each from the particles as read (so a
    model that adapts from the previous h adapts once), and writes the
    cloud's rho and h back to the start time. Gravity is ignored.

Usage
    sphDensity [-cloud name] [-repeats N]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphCloud.H"
#include "clockValue.H"
#include "safeTimeWrite.H"
#include "timeCompleteness.H"

int main(int argc, char *argv[])
{
    argList::addNote("SPH density estimate of a cloud, timed, written back");
    argList::addOption("cloud", "name", "cloud name (default: sph)");
    argList::addOption("repeats", "N", "timed evaluations (default 5)");

    // Serial only: each processor would see a part of the case alone
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word cloudName(args.getOrDefault<word>("cloud", "sph"));
    const label repeats = args.getOrDefault<label>("repeats", 5);
    if (repeats < 1)
    {
        FatalErrorInFunction
            << "-repeats must be >= 1, not " << repeats << exit(FatalError);
    }

    timeCompleteness::checkStart(runTime, cloudName);
    sphCloud cloud(cloudName, mesh, Zero);

    // The cheapest of the repeats: this machine's timings vary run to run
    scalar best = VGREAT;
    for (label r = 0; r < repeats; ++r)
    {
        cloud.resetState();
        const clockValue start(true);
        cloud.estimateDensity(true);
        best = min(best, scalar(start.elapsed()));
    }
    const scalarField& h = cloud.state().h;
    Info<< "Density estimate of " << cloud.state().size() << " particles: "
        << best << " s (fastest of " << repeats << "), h in ["
        << min(h) << ", " << max(h) << "]" << nl;

    cloud.storeParticles();
    safeTimeWrite::write(runTime, [&]{ cloud.write(); }, true);

    Info<< "End\n" << endl;
    return 0;
}


// ************************************************************************* //
