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
    The end-of-run figures: particle-steps/s, particles lost, list builds,
    mass, the control's share of the wall time, the halo's cost in
    parallel, the solver's and the regime monitor's summaries.

\*---------------------------------------------------------------------------*/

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
