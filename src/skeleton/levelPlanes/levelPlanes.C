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

#include "levelPlanes.H"
#include "keywords.H"
#include "error.H"

Foam::vector Foam::levelPlanes::readDirection(const dictionary& dict)
{
    const vector d = keywords::getOrDefault<vector>(dict, "direction", vector(0, 0, 1));
    if (mag(d) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "direction " << d << " is zero: give the height direction,"
            << " e.g. direction (0 0 1);" << exit(FatalIOError);
    }
    return d/mag(d);
}


Foam::vector Foam::levelPlanes::perpendicular(const vector& d)
{
    // Any unit vector not parallel to d seeds it
    const vector seed = mag(d.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0);
    return normalised(seed - (seed & d)*d);
}


Foam::label Foam::levelPlanes::readLevels
(
    const dictionary& dict,
    const label defaultLevels
)
{
    const label K =
        defaultLevels > 0
      ? keywords::getOrDefault<label>(dict, "levels", defaultLevels)
      : keywords::get<label>(dict, "levels");
    // Each level slices the whole surface: levels x triangles of work, so a
    // typo of a few zeros runs for hours
    if (K < 1 || K > 10000)
    {
        FatalIOErrorInFunction(dict)
            << "levels " << K << " is out of range [1, 10000]: the number of"
            << " level planes K (each slices the whole surface)"
            << exit(FatalIOError);
    }
    return K;
}


Foam::levelPlanes::levelPlanes(const dictionary& dict, const label defaultLevels)
:
    d_(readDirection(dict)),
    K_(readLevels(dict, defaultLevels)),
    zMin_(0),
    dz_(1),
    shift_(0)
{
    e1_ = perpendicular(d_);
    e2_ = d_ ^ e1_;
}


void Foam::levelPlanes::setRange(const scalar zMin, const scalar zMax)
{
    zMin_ = zMin;
    dz_ = max(zMax - zMin, VSMALL)/K_;
    shift_ = 1e-7*dz_;
}


// ************************************************************************* //
