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

#include "regimeMonitor.H"
#include "sphCloud.H"
#include "pressureSolver.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    namespace cloudFunctions
    {
        defineTypeNameAndDebug(regimeMonitor, 0);
        addNamedToRunTimeSelectionTable(cloudFunction, regimeMonitor, dictionary, regime);
    }
}


Foam::cloudFunctions::regimeMonitor::regimeMonitor
(
    const dictionary& dict,
    const sphCloud& cloud
)
:
    cloudFunction(dict, cloud),
    maxMach_(0),
    maxCompression_(0)
{}


void Foam::cloudFunctions::regimeMonitor::postStep(const pressureSolver& solver)
{
    const sphCloud& cloud = cloud_;
    const scalar c0 = solver.soundSpeed();
    const word t = cloud.mesh().time().timeName();
    // An incompressible solver (c0 = 0) has no Mach number to leave
    const scalar mach = c0 > 0 ? cloud.maxSpeed()/c0 : 0;
    const scalar compression = cloud.maxDensityError();
    if (mach > machLimit && machTime_.empty())
    {
        machTime_ = t;
        WarningInFunction
            << "Mach number max|U|/c0 = " << mach << " at t = " << t
            << " is above " << machLimit << ": the weakly compressible model"
            << " no longer holds the density near rho0. Raise c0 in"
            << " equationOfState to about 10 x the fastest flow" << endl;
    }
    if (compression > compressionLimit && compressionTime_.empty())
    {
        compressionTime_ = t;
        WarningInFunction
            << "compression max(rho/rho0 - 1) = " << compression << " at t = "
            << t << " is above " << compressionLimit << ": "
            << (
                   c0 > 0
                 ? "raise c0 in equationOfState (the compression goes as (U/c0)^2)"
                 : "lower the pressure solver's tolerance or the step (CFL)"
               ) << endl;
    }
    maxMach_ = max(maxMach_, mach);
    maxCompression_ = max(maxCompression_, compression);
}


void Foam::cloudFunctions::regimeMonitor::summary(const pressureSolver&) const
{
    Info<< "Regime: max Mach " << maxMach_ << ", max compression "
        << 100*maxCompression_ << " %";
    if (machTime_.size()) Info<< "  (Mach above " << machLimit << " from t = " << machTime_ << ")";
    if (compressionTime_.size()) Info<< "  (compression above " << 100*compressionLimit << " % from t = " << compressionTime_ << ")";
    Info<< nl;
}
