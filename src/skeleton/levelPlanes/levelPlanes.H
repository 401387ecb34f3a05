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
    Foam::levelPlanes

Description
    The K + 1 level planes of eq. 4.1 along a height direction d:
        z_k = z_min + k (z_max - z_min)/K,  k = 0..K,
    and the slabs between them. The K - 1 inner planes are raised by
    1e-7 of a slab so that no vertex of a generated (structured) mesh lies
    exactly on one: every face then crosses a plane properly or not at all.

    Reads from a dictionary: direction (default (0 0 1), normalised; zero is
    an error) and levels K (>= 1).

\*---------------------------------------------------------------------------*/

#ifndef levelPlanes_H
#define levelPlanes_H

#include "dictionary.H"
#include "point.H"

namespace Foam
{

class levelPlanes
{
    vector d_;
    //- In-plane axes, (e1, e2, d) right-handed
    vector e1_, e2_;
    label K_;
    scalar zMin_, dz_, shift_;

public:

    //- Direction and K from dict; zMin, zMax: the heights spanned
    levelPlanes(const dictionary& dict, const label defaultLevels = -1);

    //- Set the span (the target's extent along d)
    void setRange(const scalar zMin, const scalar zMax);

    static vector readDirection(const dictionary& dict);

    //- A unit vector normal to the unit vector d
    static vector perpendicular(const vector& d);
    static label readLevels(const dictionary& dict, const label defaultLevels = -1);

    const vector& direction() const { return d_; }
    const vector& e1() const { return e1_; }
    const vector& e2() const { return e2_; }
    label K() const { return K_; }
    scalar zMin() const { return zMin_; }
    scalar zMax() const { return zMin_ + K_*dz_; }
    scalar dz() const { return dz_; }

    scalar height(const point& p) const { return d_ & p; }

    //- Plane k (0..K); inner planes carry the shift
    scalar plane(const label k) const
    {
        return zMin_ + k*dz_ + ((k > 0 && k < K_) ? shift_ : 0);
    }

    //- Slab (0..K-1) holding height z
    label slab(const scalar z) const
    {
        const label k = label(std::floor((z - zMin_ - shift_)/dz_));
        return k < 0 ? 0 : (k >= K_ ? K_ - 1 : k);
    }

    //- Mid-height of slab k
    scalar mid(const label k) const { return 0.5*(plane(k) + plane(k + 1)); }
};

} // End namespace Foam

#endif
