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
    Foam::equationsOfState::tait

Description
    Tait state p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2/gamma, seed eq. 2.16 (Monaghan 1994; Batchelor's gamma = 7 for water). c0 is usually 10 x the largest flow speed so density varies by about 1 %.

SourceFiles
    tait.C

\*---------------------------------------------------------------------------*/

#ifndef equationsOfState_tait_H
#define equationsOfState_tait_H

#include "equationOfState.H"

namespace Foam
{
namespace equationsOfState
{

class tait
:
    public equationOfState
{
    const scalar c0_;
    const scalar gamma_;
    const scalar B_;

public:

    TypeName("tait");

    explicit tait(const dictionary& dict);

    virtual scalar pressure(const scalar rho) const
    {
        const scalar r = rho/rho0_;
        // gamma = 7 is the common case: avoid pow() in the per-particle loop
        if (gamma_ == 7) { const scalar r2 = r*r; return B_*(r2*r2*r2*r - 1); }
        return B_*(pow(r, gamma_) - 1);
    }

    virtual scalar density(const scalar p) const
    {
        return rho0_*pow(max(p/B_ + 1, SMALL), 1/gamma_);
    }

    virtual scalar c0() const
    {
        return c0_;
    }
};

} // End namespace equationsOfState
} // End namespace Foam

#endif
