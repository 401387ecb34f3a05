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
    Foam::stepLimits

Description
    The time-step limit every pressure solver applies, read from its
    dictionary (`CFL 0.4; forceFactor 0.25; viscousFactor 0.125;`): the
    smallest of the CFL limit CFL h/(c + |v|max), the force limit
    forceFactor sqrt(h/|a|max) and the viscous limit viscousFactor h^2/nu
    (Monaghan 1992; Morris et al. 1997). The signal speed c is the sound
    speed c0 for the weakly compressible solver (acoustic CFL) and 0 for
    the incompressible ones (flow CFL).

SourceFiles
    stepLimits.C

\*---------------------------------------------------------------------------*/

#ifndef stepLimits_H
#define stepLimits_H

#include "dictionary.H"
#include "sphFluidState.H"

namespace Foam
{

class stepLimits
{
    const scalar CFL_;
    const scalar forceFactor_;
    const scalar viscousFactor_;

public:

    //- The largest CFL at which every smoothing-length model stayed
    //  bounded in the stability study (README): above it, a warning
    static constexpr scalar stableCFL = 1.6;

    explicit stepLimits(const dictionary& dict);

    scalar CFL() const { return CFL_; }

    //- Largest stable step for the current state at signal speed c
    //  (with a speed floor: the CFL speed is at least vFloor)
    scalar maxDeltaT
    (
        const sphFluidState& s,
        const scalar c,
        const scalar nu,
        const scalar vFloor = 0
    ) const;
};

} // End namespace Foam

#endif
