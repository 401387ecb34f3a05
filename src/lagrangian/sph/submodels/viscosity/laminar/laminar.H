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
    Foam::viscosityModels::laminar

Description
    Laminar (Newtonian) viscosity in the form of Morris, Fox & Zhu 1997:
        a_i += sum_j m_j (mu_i + mu_j)/(rho_i rho_j)
               (r_ij . grad W_ij)/(r_ij^2 + 0.01 h_ij^2) v_ij,  mu = rho nu
    It uses the kernel's first derivative only, so it is accurate with any
    kernel of the family.
    The pair term is evaluated in the cloud's single momentum pass
    (viscousCoeffs.H); this class holds and checks the coefficients.

SourceFiles
    laminar.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_laminar_H
#define viscosityModels_laminar_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class laminar
:
    public viscosityModel
{
    const scalar nu_;

public:

    TypeName("laminar");

    explicit laminar(const dictionary& dict);

    virtual void addCoeffs(viscousCoeffs& coeffs) const;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
