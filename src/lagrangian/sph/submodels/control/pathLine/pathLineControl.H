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
    Foam::controlModels::pathLine

Description
    Path-defining control (seed 2.3, 4.3): the control particles follow a
    user path, the polyline through `points` or OpenFOAM's Catmull-Rom
    spline through them (`spline yes`), as the skeleton library's pathLine.
    Its arc length s(t) advances at `speed` from `startTime` (default 0),
    or through arrival `times`, one per point; at the end it stops. The
    `particles` fluid particles (default 1) nearest to the first point
    start the control particles, which then move rigidly with the path,
    x_c(t) = x_c(0) + p(s(t)) - p(0), at ds/dt along its tangent.

        control
        {
            type        pathLine;
            points      ((0.1 0.1 0) (0.2 0.25 0) (0.3 0.1 0));
            spline      yes;            // default no
            speed       0.5;            // or: times (0 0.4 0.8);
            particles   5;
            // and controlModel's keywords (interpretation, attraction, ...)
        }

SourceFiles
    pathLineControl.C

\*---------------------------------------------------------------------------*/

#ifndef controlModels_pathLine_H
#define controlModels_pathLine_H

#include "controlModel.H"

namespace Foam
{
namespace controlModels
{

class pathLine
:
    public controlModel
{
    //- The fine polyline and its cumulative arc length
    pointField curve_;
    scalarField s_;

    //- Arrival times and arc lengths at the user's points (speed: two)
    scalarField tKnot_, sKnot_;

    const label nParticles_;

    //- The control kernel length before its density weight
    scalar hc_;

    //- Arc length and its rate at time t
    void arc(const scalar t, scalar& s, scalar& dsdt) const;

    //- Point and unit tangent at arc length s
    void at(const scalar s, point& p, vector& tangent) const;

public:

    TypeName("pathLine");

    pathLine(const dictionary& dict, const fileName& surfaceDir);

    virtual void initialise
    (
        const sphFluidState& s,
        const scalar t,
        const pointField& origins
    );

    virtual void move(const scalar t);
};

} // End namespace controlModels
} // End namespace Foam

#endif
