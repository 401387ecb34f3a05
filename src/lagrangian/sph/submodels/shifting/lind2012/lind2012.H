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
    Foam::shiftingModels::lind2012

Description
    Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231; the
    coefficient of Skillen et al. 2013): each step moves particle i by
        dr_i = -A h_i |u_i| dt grad C_i,
        grad C_i = sum_j V_j (1 + R (W_ij/W(dp))^n) grad_i W_ij
    over its fluid and wall neighbours (V_j = m_j/rho_j, walls at rho0; dp
    the spacing), so particles spread evenly; the R term keeps pairs from
    closing up (tensile instability). Near a free surface the gradient only
    says the fluid ends: no shift where sum_j V_j W_ij < `surface`.

        shifting
        {
            type        lind2012;
            A           2;      // Skillen et al.'s 1-6
            R           0.2;
            n           4;
            surface     0.95;   // kernel sum below which no shift
            maxShift    0.1;    // cap on |dr_i|, in h_i
        }

SourceFiles
    lind2012.C

\*---------------------------------------------------------------------------*/

#ifndef shiftingModels_lind2012_H
#define shiftingModels_lind2012_H

#include "shiftingModel.H"

namespace Foam
{
namespace shiftingModels
{

class lind2012
:
    public shiftingModel
{
    const scalar A_;
    const scalar R_;
    //- An integer power: a multiplication a pair, not a pow()
    const label n_;
    const scalar surface_;
    const scalar maxShift_;

public:

    TypeName("lind2012");

    explicit lind2012(const dictionary& dict);

    virtual void shifts
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const scalar dt,
        const scalar rho0,
        const bool walls,
        vectorField& dr
    ) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace shiftingModels
} // End namespace Foam

#endif
