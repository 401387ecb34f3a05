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
    Foam::cloudFunctions::regimeMonitor

Description
    The cloud function `regime` (on by default): watches a weakly compressible run for leaving the regime its model is
    valid in: a Mach number max|U|/c0 above 0.3 (density errors grow as
    Ma^2, about 9 % there: Monaghan 1994) or a compression max(rho/rho0-1)
    above 10 %. Warns once for each, at the time it first happens, and
    prints the run's maxima at the end; the run goes on.

SourceFiles
    regimeMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef regimeMonitor_H
#define regimeMonitor_H

#include "cloudFunction.H"
#include "scalar.H"
#include "word.H"

namespace Foam
{
namespace cloudFunctions
{

class regimeMonitor
:
    public cloudFunction
{
    scalar maxMach_;
    scalar maxCompression_;
    word machTime_;
    word compressionTime_;

public:

    static constexpr scalar machLimit = 0.3;
    static constexpr scalar compressionLimit = 0.1;

    TypeName("regime");

    regimeMonitor(const dictionary& dict, const sphCloud& cloud);

    //- Update the maxima with the cloud's state, Mach numbers against
    //  the solver's sound speed (0: none, an incompressible solver); warn
    //  on the first crossing of each limit
    virtual void postStep(const pressureSolver& solver);

    scalar maxMach() const { return maxMach_; }
    scalar maxCompression() const { return maxCompression_; }

    //- One line: the maxima and when a limit was first crossed
    virtual void summary(const pressureSolver&) const;
};

} // End namespace cloudFunctions
} // End namespace Foam

#endif
