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
    Foam::viscosityModels::artificial

Description
    Monaghan's artificial viscosity (Monaghan 1992), acting only on
    approaching pairs:
        Pi_ij = (-alpha c0 mu_ij + beta mu_ij^2)/rho_ij,
        mu_ij = h_ij (v_ij . r_ij)/(r_ij^2 + 0.01 h_ij^2)  (v_ij . r_ij < 0)
        a_i  -= sum_j m_j Pi_ij grad W_ij
    In 2D its shear viscosity is about alpha c0 h/8: keep alpha as small as
    stability allows, or it slows a dam-break front for the wrong reason.
    The pair term is evaluated in the cloud's single momentum pass
    (viscousCoeffs.H); this class holds and checks the coefficients.

SourceFiles
    artificial.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_artificial_H
#define viscosityModels_artificial_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class artificial
:
    public viscosityModel
{
    const scalar alpha_;
    const scalar beta_;

public:

    TypeName("artificial");

    explicit artificial(const dictionary& dict);

    virtual void addCoeffs(viscousCoeffs& coeffs) const;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
