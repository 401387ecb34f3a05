/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Function
    Foam::volumeParcels

Description
    A target's volume cut into n parcels of about equal volume, for
    keyFrame's `parcels n`: points of a lattice inside the target (about
    20 per parcel; in 2D in the run's plane) grouped by k-means (Lloyd's
    iterations from every (M/n)-th lattice point, so the same target gives
    the same parcels), then evened out by a power diagram whose weights
    move each parcel's count towards the mean. Returns each parcel's centroid and its kernel length
    h = r_p, the radius of a sphere (2D: disc) of the parcel's volume, so
    that the supports (radius 2 r_p) of neighbouring parcels overlap and
    their union covers the target. Two frames of the same volume have the
    same number of equal parcels, so a one-to-one minimum-cost matching
    of them is a transport of the fluid's volume (Thuerey et al. 2006's
    volume-sampled control particles, matched as an optimal transport).

\*---------------------------------------------------------------------------*/

#ifndef volumeParcels_H
#define volumeParcels_H

#include "pointField.H"
#include "scalarField.H"

namespace Foam
{

class targetSurface;

//- emptyDir >= 0: 2D, the lattice in the plane x[emptyDir] = planeCoord
void volumeParcels
(
    const targetSurface& target,
    const label n,
    const label emptyDir,
    const scalar planeCoord,
    pointField& centres,
    scalarField& h
);

} // End namespace Foam

#endif
