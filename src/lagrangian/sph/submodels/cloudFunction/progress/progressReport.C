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

#include "progressReport.H"
#include "sphCloud.H"
#include "controlModel.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    namespace cloudFunctions
    {
        defineTypeNameAndDebug(progressReport, 0);
        addNamedToRunTimeSelectionTable(cloudFunction, progressReport, dictionary, progress);
    }
}


Foam::cloudFunctions::progressReport::progressReport
(
    const dictionary& dict,
    const sphCloud& cloud
)
:
    cloudFunction(dict, cloud),
    reportInterval_
    (
        keywords::getOrDefault<label>
        (
            cloud.mesh().time().controlDict(), "reportInterval", 1
        )
    ),
    steps_(0)
{
    if (reportInterval_ < 1)
    {
        FatalIOErrorInFunction(cloud.mesh().time().controlDict())
            << "reportInterval " << reportInterval_ << " must be >= 1 (steps)"
            << exit(FatalIOError);
    }
}


void Foam::cloudFunctions::progressReport::open()
{
    line_.reset(new progressLine(cloud_.mesh().time()));
}


void Foam::cloudFunctions::progressReport::postStep(const pressureSolver&)
{
    ++steps_;
    const Time& runTime = cloud_.mesh().time();
    if (steps_ % reportInterval_ == 0 || runTime.writeTime())
    {
        Info<< "Time = " << runTime.timeName()
            << "  dt = " << runTime.deltaTValue()
            << "  N = " << cloud_.nParticles()
            << "  max(rho/rho0-1) = " << cloud_.maxDensityError()
            << "  KE = " << cloud_.kineticEnergy() << nl;
    }
    line_->update(steps_);
}


void Foam::cloudFunctions::progressReport::summary(const pressureSolver&) const
{
    const scalar elapsed = line_->elapsed();
    const label nParticles = cloud_.nParticles();
    Info<< nl << "Steps = " << steps_
        << "  particle-steps/s = "
        << scalar(nParticles)*steps_/max(elapsed, SMALL)
        << "  particles lost = " << cloud_.nLost()
        << "  neighbour lists built = " << cloud_.nListBuilds()
        << "  mass = " << cloud_.totalMass() << nl;
    if (cloud_.control().active())
    {
        Info<< "Control: " << cloud_.controlSeconds() << " s of the wall time ("
            << 100*cloud_.controlSeconds()/max(elapsed, SMALL) << " %)" << nl;
    }
    if (Pstream::parRun())
    {
        // What the halo costs: ghosts against owned particles, and the
        // values sent per step (refreshes and migrations excluded)
        const label steps = max(steps_, 1);
        Info<< "Parallel: " << Pstream::nProcs() << " processors, halo "
            << cloud_.nHalo() << " ghosts ("
            << 100.0*cloud_.nHalo()/max(nParticles, 1)
            << " % of the particles) at the last list build, "
            << cloud_.haloBytes()/steps << " bytes sent per step in "
            << scalar(cloud_.haloExchanges())/steps << " exchanges, "
            << cloud_.nMigrated() << " particles migrated" << nl;
    }
    Info<< "WallTime = " << elapsed << " s" << nl;
}
