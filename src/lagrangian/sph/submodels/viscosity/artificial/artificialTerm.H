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
    Foam::artificialTerm

Description
    The pair term of Monaghan's artificial viscosity (Monaghan 1992), on
    approaching pairs only:
        Pi_ij = (-alpha c0 mu_ij + beta mu_ij^2)/rho_ij,
        mu_ij = h_ij (v_ij . r_ij)/(r_ij^2 + 0.01 h_ij^2)  (v_ij . r_ij < 0)
        a_i  -= sum_j m_j Pi_ij grad W_ij
    Linear in (alpha, beta): several models add their coefficients.

\*---------------------------------------------------------------------------*/

#ifndef artificialTerm_H
#define artificialTerm_H

#include "viscousPair.H"

namespace Foam
{

struct artificialTerm
{
    scalar alpha = 0;
    scalar beta = 0;

    bool active() const { return alpha > 0 || beta > 0; }

    inline void add(const viscousPair& p, scalar& f, vector&) const
    {
        // Branch-free min: the sign of v.r is unpredictable pair to pair
        const scalar vr = p.vij & p.rij;
        const scalar mu = p.hij*(vr < 0 ? vr : 0)/(p.r2 + 0.01*p.hij*p.hij);
        f += (-alpha*p.c0*mu + beta*mu*mu)/(0.5*(p.rhoI + p.rhoJ));
    }

    //- A stabiliser only: nothing at a no-slip wall
    inline void addWall(const viscousPair&, vector&) const {}
};

} // End namespace Foam

#endif
