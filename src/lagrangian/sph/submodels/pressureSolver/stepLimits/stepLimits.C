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

#include "stepLimits.H"
#include "keywords.H"

Foam::stepLimits::stepLimits(const dictionary& dict)
:
    CFL_(keywords::getOrDefault<scalar>(dict, "CFL", 0.4)),
    forceFactor_(keywords::getOrDefault<scalar>(dict, "forceFactor", 0.25)),
    viscousFactor_(keywords::getOrDefault<scalar>(dict, "viscousFactor", 0.125))
{
    // Ranges: the stability study (README) ran CFL 0.2-6.4; the force and
    // viscous factors are 0.25 and 0.125 in Monaghan (1992, 2005)
    if (!(CFL_ > 0) || CFL_ > 6.4)
    {
        FatalIOErrorInFunction(dict)
            << "CFL " << CFL_ << " is out of range (0, 6.4]: the stability"
            << " study found every model stable to 1.6 and the dam break"
            << " unstable from 3.2 (default 0.4)" << exit(FatalIOError);
    }
    if (!(forceFactor_ > 0) || forceFactor_ > 1 || !(viscousFactor_ > 0) || viscousFactor_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "forceFactor " << forceFactor_ << " and viscousFactor "
            << viscousFactor_ << " must be in (0, 1] (defaults 0.25, 0.125)"
            << exit(FatalIOError);
    }
    if (CFL_ > stableCFL)
    {
        IOWarningInFunction(dict)
            << "CFL " << CFL_ << " is above " << stableCFL << ", the largest"
            << " at which every smoothing-length model stayed bounded in the"
            << " stability study (the dam break fails from 3.2)" << endl;
    }
}


Foam::scalar Foam::stepLimits::maxDeltaT
(
    const sphFluidState& s,
    const scalar c,
    const scalar nu,
    const scalar vFloor
) const
{
    scalar hMin = GREAT, v2Max = 0, a2Max = 0;
    const label n = s.size();
    #pragma omp parallel for reduction(min:hMin) reduction(max:v2Max, a2Max)
    for (label i = 0; i < n; ++i)
    {
        hMin = min(hMin, s.h[i]);
        v2Max = max(v2Max, magSqr(s.U[i]));
        a2Max = max(a2Max, magSqr(s.a[i]));
    }
    reduce(hMin, minOp<scalar>());
    reduce(v2Max, maxOp<scalar>());
    reduce(a2Max, maxOp<scalar>());
    const scalar speed = max(c + sqrt(v2Max), vFloor);
    scalar dt = speed > 0 ? CFL_*hMin/speed : GREAT;
    if (a2Max > 0) dt = min(dt, forceFactor_*sqrt(hMin/sqrt(a2Max)));
    if (nu > 0) dt = min(dt, viscousFactor_*hMin*hMin/nu);
    return dt;
}
