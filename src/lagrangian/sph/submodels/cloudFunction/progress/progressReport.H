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
    Foam::cloudFunctions::progressReport

Description
    The cloud function `progress` (on by default): the step's line every
    reportInterval steps (controlDict, default 1) and at write times, the
    progress line with its ETA (progressLine), and at the end the run's
    figures: particle-steps/s, particles lost, list builds, mass, the
    control's share of the wall time, the halo's cost in parallel and the
    wall time.

SourceFiles
    progressReport.C

\*---------------------------------------------------------------------------*/

#ifndef progressReport_H
#define progressReport_H

#include "cloudFunction.H"
#include "progressLine.H"

namespace Foam
{
namespace cloudFunctions
{

class progressReport
:
    public cloudFunction
{
    const label reportInterval_;
    label steps_;
    autoPtr<progressLine> line_;

public:

    TypeName("progress");

    progressReport(const dictionary& dict, const sphCloud& cloud);

    //- The clock starts
    virtual void open();

    virtual void postStep(const pressureSolver&);

    virtual void summary(const pressureSolver&) const;
};

} // End namespace cloudFunctions
} // End namespace Foam

#endif
