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
    Foam::sphKernels::spiky

Description
    Spiky kernel of Mueller et al. 2003 (their pressure kernel: its gradient does not vanish at r = 0, so close particles still repel): f = (2 - q)^3.

    Support radius 2h: q = r/h in [0, 2].

SourceFiles
    spiky.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_spiky_H
#define sphKernels_spiky_H

#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

class spiky
:
    public sphKernel
{
public:

    TypeName("spiky");

    spiky(const dictionary& dict, const label nDim)
    :
        sphKernel(dict, nDim)
    {}

    virtual scalar f(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 2 - q;
        return s*s*s;
    }

    virtual scalar dfdq(const scalar q) const
    {
        if (q >= 2) return 0;
        const scalar s = 2 - q;
        return -3*s*s;
    }

    virtual scalar d2fdq2(const scalar q) const
    {
        if (q >= 2) return 0;
        return 6*(2 - q);
    }

    virtual scalar sigma() const
    {
        return nDim_ == 2 ? 10.0/(constant::mathematical::pi*32.0) : 15.0/(constant::mathematical::pi*64.0);
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
