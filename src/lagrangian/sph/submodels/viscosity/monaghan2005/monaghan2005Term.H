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
    Foam::monaghan2005Term

Description
    The pair term of laminar viscosity in Monaghan's momentum-conserving
    form (Monaghan 2005, Rep. Prog. Phys. 68, sec. 6), on every pair:
        Pi_ij = -2 (d + 2) nu (v_ij . r_ij)/(rho_ij (r_ij^2 + 0.01 h_ij^2)),
        a_i  -= sum_j m_j Pi_ij grad W_ij,   rho_ij = (rho_i + rho_j)/2
    A central force, antisymmetric in the pair: linear and angular momentum
    are conserved. For div v = 0 its continuum limit is nu lap v (hence
    2 (d + 2)): the artificial viscosity's linear term with alpha c0 h =
    2 (d + 2) nu, on receding pairs too. The limit needs isotropic fourth
    kernel moments, which a square lattice at small h/dx lacks, so it wants
    h of 2 dx or more (measured: tests/README.md, monaghan2005).

\*---------------------------------------------------------------------------*/

#ifndef monaghan2005Term_H
#define monaghan2005Term_H

#include "viscousPair.H"

namespace Foam
{

struct monaghan2005Term
{
    scalar nu = 0;

    bool active() const { return nu > 0; }

    inline void add(const viscousPair& p, scalar& f, vector&) const
    {
        f -=
            2*(p.nDim + 2)*nu*(p.vij & p.rij)
           /(0.5*(p.rhoI + p.rhoJ)*(p.r2 + 0.01*p.hij*p.hij));
    }

    //- With a wall particle: the same central form, so the wall stress
    //  is the fluid's
    inline void addWall(const viscousPair& p, vector& ai) const
    {
        scalar f = 0;
        add(p, f, ai);
        ai -= p.mj*f*p.gradW*p.rij;
    }
};

} // End namespace Foam

#endif
