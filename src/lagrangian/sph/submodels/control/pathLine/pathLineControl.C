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

#include "pathLineControl.H"
#include "keywords.H"
#include "pathLine.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include <numeric>

namespace Foam
{
namespace controlModels
{
    defineTypeNameAndDebug(pathLine, 0);
    addToRunTimeSelectionTable(controlModel, pathLine, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::controlModels::pathLine::pathLine
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    controlModel(dict, surfaceDir),
    nParticles_(keywords::getOrDefault<label>(dict, "particles", 1)),
    hc_(0)
{
    // The keyFrame options need a target's surface and skeleton
    for (const word key : {"shape", "edgeSpacing"})
    {
        if (keywords::found(dict, key))
        {
            FatalIOErrorInFunction(dict)
                << key << ": a keyFrame option (the shape term, control"
                << " particles along a target's skeleton); a pathLine has no"
                << " target (use type keyFrame)" << exit(FatalIOError);
        }
    }
    // The skeleton library's path: its checks, its spline
    const skeletonModels::pathLine path(dict, surfaceDir);
    curve_ = path.curve();
    s_.setSize(curve_.size(), Zero);
    for (label k = 1; k < curve_.size(); ++k)
    {
        s_[k] = s_[k - 1] + mag(curve_[k] - curve_[k - 1]);
    }
    if (nParticles_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "particles must be >= 1 (control particles at the path's start)"
            << exit(FatalIOError);
    }

    const label nPoints = keywords::get<pointField>(dict, "points").size();
    const label stride = (curve_.size() - 1)/(nPoints - 1);
    if (keywords::found(dict, "times"))
    {
        tKnot_ = keywords::get<scalarField>(dict, "times");
        if (tKnot_.size() != nPoints)
        {
            FatalIOErrorInFunction(dict)
                << "times: one arrival time per point (" << nPoints
                << "), got " << tKnot_.size() << exit(FatalIOError);
        }
        sKnot_.setSize(nPoints);
        forAll(sKnot_, k)
        {
            sKnot_[k] = s_[k*stride];
            if (k && !(tKnot_[k] > tKnot_[k - 1]))
            {
                FatalIOErrorInFunction(dict)
                    << "times must increase: " << tKnot_[k - 1] << " then "
                    << tKnot_[k] << exit(FatalIOError);
            }
        }
    }
    else
    {
        const scalar speed = keywords::get<scalar>(dict, "speed");
        if (speed <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "speed must be positive (or give arrival times), not "
                << speed << exit(FatalIOError);
        }
        const scalar t0 = keywords::getOrDefault<scalar>(dict, "startTime", 0);
        tKnot_ = scalarField(List<scalar>({t0, t0 + s_.last()/speed}));
        sKnot_ = scalarField(List<scalar>({0, s_.last()}));
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::controlModels::pathLine::arc
(
    const scalar t,
    scalar& s,
    scalar& dsdt
) const
{
    if (t <= tKnot_.first() || t >= tKnot_.last())
    {
        s = t <= tKnot_.first() ? 0 : s_.last();
        dsdt = 0;
        return;
    }
    label k = 0;
    while (t > tKnot_[k + 1]) ++k;
    dsdt = (sKnot_[k + 1] - sKnot_[k])/(tKnot_[k + 1] - tKnot_[k]);
    s = sKnot_[k] + dsdt*(t - tKnot_[k]);
}


void Foam::controlModels::pathLine::at
(
    const scalar s,
    point& p,
    vector& tangent
) const
{
    label k = 0;
    while (k < s_.size() - 2 && s > s_[k + 1]) ++k;
    const vector seg = curve_[k + 1] - curve_[k];
    const scalar f = min(max((s - s_[k])/max(mag(seg), VSMALL), 0.0), 1.0);
    p = curve_[k] + f*seg;
    tangent = seg/max(mag(seg), VSMALL);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::controlModels::pathLine::initialise
(
    const sphFluidState& s,
    const scalar t,
    const pointField& origins
)
{
    if (origins.size())
    {
        origin_ = origins;
    }
    else
    {
        // The nParticles fluid particles nearest to the path's start
        const point& p0 = curve_.first();
        labelList order(s.size());
        scalarField d2(magSqr(s.x - p0));
        std::iota(order.begin(), order.end(), 0);
        if (nParticles_ > s.size())
        {
            FatalIOErrorInFunction(dict_)
                << "particles " << nParticles_ << " is out of range [1, "
                << s.size() << "]: the control particles are fluid particles"
                << " nearest the path's start" << exit(FatalIOError);
        }
        const label n = nParticles_;
        std::partial_sort
        (
            order.begin(), order.begin() + n, order.end(),
            [&](const label a, const label b) { return d2[a] < d2[b]; }
        );
        origin_ = pointField(s.x, SubList<label>(order, n));
    }
    hc_ = defaultLength(s);
    move(t);
}


void Foam::controlModels::pathLine::move(const scalar t)
{
    scalar s, dsdt;
    arc(t, s, dsdt);
    point p, p0;
    vector tangent, t0;
    at(s, p, tangent);
    at(0, p0, t0);
    x_ = origin_ + (p - p0);
    U_.setSize(origin_.size());
    U_ = dsdt*tangent;
    h_ = scalarField(origin_.size(), hc_);
}


// ************************************************************************* //
