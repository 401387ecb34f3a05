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
    Foam::laminarTerm

Description
    The pair term of laminar viscosity in the form of Morris, Fox & Zhu
    (1997), mu = rho nu:
        a_i += sum_j m_j nu (1/rho_i + 1/rho_j)
               (r_ij . grad W_ij)/(r_ij^2 + 0.01 h_ij^2) v_ij
    The force is along v_ij, not r_ij: it conserves linear momentum but not
    angular momentum (monaghan2005 does both).

\*---------------------------------------------------------------------------*/

#ifndef laminarTerm_H
#define laminarTerm_H

#include "viscousPair.H"

namespace Foam
{

struct laminarTerm
{
    scalar nu = 0;

    bool active() const { return nu > 0; }

    //- The factor of v_ij; gradW = (dW/dr)/r, invRhoSum = 1/rho_i + 1/rho_j
    //  (the walls' no-slip term uses it too)
    inline scalar factor
    (
        const scalar r2, const scalar hij, const scalar gradW,
        const scalar invRhoSum
    ) const
    {
        return nu*invRhoSum*r2*gradW/(r2 + 0.01*hij*hij);
    }

    inline void add(const viscousPair& p, scalar&, vector& ai) const
    {
        ai += p.mj*factor(p.r2, p.hij, p.gradW, p.invRhoI + p.invRhoJ)*p.vij;
    }

    //- With a wall particle (v_ij = v_i - v_wall's dummy): the same form
    inline void addWall(const viscousPair& p, vector& ai) const
    {
        scalar f = 0;
        add(p, f, ai);
    }
};

} // End namespace Foam

#endif
