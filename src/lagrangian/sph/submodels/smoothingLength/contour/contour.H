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
    Foam::smoothingLengthModels::contour

Description
    The contour weight alone: contourDensity with w_d = 1, so only the
    control particles at the skeleton's nodes and the particles within
    their kernels change h (the kernel fits the node's level contour;
    seed eq. 4.2). Same dictionary as contourDensity without epsilon/mean.

SourceFiles
    contour.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModels_contour_H
#define smoothingLengthModels_contour_H

#include "contourDensity.H"

namespace Foam
{
namespace smoothingLengthModels
{

class contour
:
    public contourDensity
{
public:

    TypeName("contour");

    explicit contour(const dictionary& dict)
    :
        contourDensity(dict, false)
    {}
};

} // End namespace smoothingLengthModels
} // End namespace Foam

#endif
