/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::sphIntegrator

Description
    Base class of the weakly compressible solver's time integrators,
    selected by
    `integrator { type <name>; CFL 0.4; forceFactor 0.25; viscousFactor 0.125; }`.
    It drives a sphStepper (kick, drift, accelerations) and carries the
    step limits (stepLimits.H: acoustic CFL, force and viscous limits).

SourceFiles
    sphIntegrator.C

\*---------------------------------------------------------------------------*/

#ifndef sphIntegrator_H
#define sphIntegrator_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "sphStepper.H"
#include "stepLimits.H"

namespace Foam
{

class sphIntegrator
{
    const stepLimits limits_;

public:

    TypeName("sphIntegrator");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphIntegrator,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit sphIntegrator(const dictionary& dict) : limits_(dict) {}

    static autoPtr<sphIntegrator> New(const dictionary& dict);

    virtual ~sphIntegrator() = default;

    //- Advance by dt
    virtual void step(sphStepper& stepper, const scalar dt) const = 0;

    //- The time for which the step's last kick applied the final
    //  accelerations (control's keepForces keeps that kick)
    virtual scalar lastKick(const scalar dt) const = 0;

    const stepLimits& limits() const { return limits_; }
};

} // End namespace Foam

#endif
