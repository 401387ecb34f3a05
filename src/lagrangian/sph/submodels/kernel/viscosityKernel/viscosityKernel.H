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
    Foam::sphKernels::viscosityKernel

Description
    Viscosity kernel of Mueller et al. 2003 (their viscosity kernel: positive Laplacian everywhere), with s = q/2: f = -s^3/2 + s^2 + 1/(2s) - 1. Singular at r = 0 (only its Laplacian is used).

    Support radius 2h: q = r/h in [0, 2].

SourceFiles
    viscosityKernel.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_viscosityKernel_H
#define sphKernels_viscosityKernel_H

#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

class viscosityKernel
:
    public sphKernel
{
public:

    TypeName("viscosityKernel");

    viscosityKernel(const dictionary& dict, const label nDim)
    :
        sphKernel(dict, nDim)
    {}

    virtual scalar f(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = max(0.5*q, SMALL);
        return -0.5*s*s*s + s*s + 0.5/s - 1;
    }

    virtual scalar dfdq(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = max(0.5*q, SMALL);
        return 0.5*(-1.5*s*s + 2*s - 0.5/(s*s));
    }

    virtual scalar d2fdq2(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = max(0.5*q, SMALL);
        return 0.25*(-3*s + 2 + 1/(s*s*s));
    }

    //- Closed form: f'' + (d-1) f'/q cancels badly near q = 0 in 3D,
    //  where it is 1.5 (1 - q/2) (Mueller's 45/(pi R^6)(R - r))
    virtual scalar lapW(const scalar r, const scalar h) const
    {
        const scalar q = r/h;
        if (q >= 2) return 0;
        const scalar s = max(0.5*q, SMALL);
        const scalar lap =
            nDim_ == 3 ? 1.5*(1 - s) : 0.25*(4 - 4.5*s + 0.5/(s*s*s));
        return sigma()/powInt(h, nDim_ + 2)*lap;
    }

    virtual scalar sigma() const
    {
        return nDim_ == 2 ? 10.0/(3.0*constant::mathematical::pi*4.0) : 15.0/(2.0*constant::mathematical::pi*8.0);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
