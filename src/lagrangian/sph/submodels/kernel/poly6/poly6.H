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
    Foam::sphKernels::poly6

Description
    Poly6 kernel of Mueller et al. 2003 (the density kernel of their set), written for support radius 2h: f = (4 - q^2)^3.

    Support radius 2h: q = r/h in [0, 2].

SourceFiles
    poly6.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_poly6_H
#define sphKernels_poly6_H

#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

class poly6
:
    public sphKernel
{
public:

    TypeName("poly6");

    poly6(const dictionary& dict, const label nDim)
    :
        sphKernel(dict, nDim)
    {}

    virtual scalar f(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 4 - q*q;
        return s*s*s;
    }

    virtual scalar dfdq(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 4 - q*q;
        return -6*q*s*s;
    }

    virtual scalar d2fdq2(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 4 - q*q;
        return -6*s*s + 24*q*q*s;
    }

    virtual scalar sigma() const
    {
        return nDim_ == 2 ? 4.0/(constant::mathematical::pi*256.0) : 315.0/(64.0*constant::mathematical::pi*512.0);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
