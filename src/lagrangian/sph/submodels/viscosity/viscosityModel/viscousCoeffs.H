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
    Foam::viscousCoeffs

Description
    The summed coefficients of every viscosity model a cloud selected, and
    the per-pair terms they weight. Both terms are linear in their
    coefficients, so several models of one kind add exactly by adding
    coefficients; the cloud then evaluates pressure and all viscosity in one
    pass over the neighbour list (one load of each neighbour, not three).

    artificial (Monaghan 1992), approaching pairs only:
        Pi_ij = (-alpha c0 mu_ij + beta mu_ij^2)/rho_ij,
        mu_ij = h_ij (v_ij . r_ij)/(r_ij^2 + 0.01 h_ij^2),  a_i -= m_j Pi_ij grad W_ij
    laminar (Morris et al. 1997):
        a_i += m_j nu (1/rho_i + 1/rho_j) (r_ij . grad W_ij)/(r_ij^2 + 0.01 h_ij^2) v_ij

\*---------------------------------------------------------------------------*/

#ifndef viscousCoeffs_H
#define viscousCoeffs_H

#include "scalar.H"

namespace Foam
{

struct viscousCoeffs
{
    scalar alpha = 0;
    scalar beta = 0;
    scalar nu = 0;

    bool artificial() const { return alpha > 0 || beta > 0; }
    bool laminar() const { return nu > 0; }

    //- Pi_ij; vr = v_ij . r_ij, r2 = |r_ij|^2, rhoMean = (rho_i + rho_j)/2
    inline scalar Pi
    (
        const scalar c0, const scalar vr, const scalar r2,
        const scalar hij, const scalar rhoMean
    ) const
    {
        // Branch-free min: the sign of v.r is unpredictable pair to pair
        const scalar mu = hij*(vr < 0 ? vr : 0)/(r2 + 0.01*hij*hij);
        return (-alpha*c0*mu + beta*mu*mu)/rhoMean;
    }

    //- Factor of v_ij; gradW = (dW/dr)/r, invRhoSum = 1/rho_i + 1/rho_j
    inline scalar laminarFactor
    (
        const scalar r2, const scalar hij, const scalar gradW,
        const scalar invRhoSum
    ) const
    {
        return nu*invRhoSum*r2*gradW/(r2 + 0.01*hij*hij);
    }
};

} // End namespace Foam

#endif
