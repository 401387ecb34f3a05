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
    Foam::sphKernels::mueller2003

Description
    The kernel set of Mueller, Charypar & Gross 2003: poly6 for values
    (density), spiky for gradients (pressure), and the viscosity kernel for
    Laplacians (viscosity). Support radius 2h like every kernel here.

SourceFiles
    mueller2003.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_mueller2003_H
#define sphKernels_mueller2003_H

#include "poly6.H"
#include "spiky.H"
#include "viscosityKernel.H"

namespace Foam
{
namespace sphKernels
{

class mueller2003
:
    public poly6
{
    const spiky spiky_;
    const viscosityKernel viscosity_;

public:

    TypeName("mueller2003");

    mueller2003(const dictionary& dict, const label nDim)
    :
        poly6(dict, nDim),
        spiky_(dict, nDim),
        viscosity_(dict, nDim)
    {}

    virtual scalar dWdr(const scalar r, const scalar h) const
    {
        return spiky_.dWdr(r, h);
    }

    virtual scalar lapW(const scalar r, const scalar h) const
    {
        return viscosity_.lapW(r, h);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
