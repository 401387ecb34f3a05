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
    Foam::equationsOfState::linear

Description
    Linear (ideal-gas-like) state p = k (rho - rho0), seed eq. 2.15. Give either k or the sound speed c0 (k = c0^2).

SourceFiles
    linear.C

\*---------------------------------------------------------------------------*/

#ifndef equationsOfState_linear_H
#define equationsOfState_linear_H

#include "equationOfState.H"

namespace Foam
{
namespace equationsOfState
{

class linear
:
    public equationOfState
{
    //- Stiffness
    const scalar k_;

    static scalar readK(const dictionary& dict);

public:

    TypeName("linear");

    explicit linear(const dictionary& dict);

    virtual scalar pressure(const scalar rho) const
    {
        return k_*(rho - rho0_);
    }

    virtual scalar density(const scalar p) const
    {
        return rho0_ + p/k_;
    }

    virtual scalar c0() const
    {
        return sqrt(k_);
    }
};

} // End namespace equationsOfState
} // End namespace Foam

#endif
