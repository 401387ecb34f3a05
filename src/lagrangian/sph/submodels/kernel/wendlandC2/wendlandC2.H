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
    Foam::sphKernels::wendlandC2

Description
    Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012): no pairing instability, the usual choice for WCSPH at larger h/dx.

    Support radius 2h: q = r/h in [0, 2].

SourceFiles
    wendlandC2.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_wendlandC2_H
#define sphKernels_wendlandC2_H

#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

class wendlandC2
:
    public sphKernel
{
public:

    TypeName("wendlandC2");

    wendlandC2(const dictionary& dict, const label nDim)
    :
        sphKernel(dict, nDim)
    {}

    virtual scalar f(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 1 - 0.5*q;
        return s*s*s*s*(2*q + 1);
    }

    virtual scalar dfdq(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 1 - 0.5*q;
        return -5*q*s*s*s;
    }

    virtual scalar d2fdq2(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 1 - 0.5*q;
        return -5*s*s*s + 7.5*q*s*s;
    }

    virtual scalar sigma() const
    {
        return nDim_ == 2 ? 7.0/(4.0*constant::mathematical::pi) : 21.0/(16.0*constant::mathematical::pi);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
