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
    Foam::sphKernels::cubicSpline

Description
    Cubic B-spline kernel (Monaghan & Lattanzio 1985; Monaghan 1992).

    Support radius 2h: q = r/h in [0, 2].

SourceFiles
    cubicSpline.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_cubicSpline_H
#define sphKernels_cubicSpline_H

#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

class cubicSpline
:
    public sphKernel
{
public:

    TypeName("cubicSpline");

    cubicSpline(const dictionary& dict, const label nDim)
    :
        sphKernel(dict, nDim)
    {}

    virtual scalar f(const scalar q) const
    {
        if (q < 1) return 1 - 1.5*q*q + 0.75*q*q*q;
        if (q < 2) { const scalar s = 2 - q; return 0.25*s*s*s; }
        return 0;
    }

    virtual scalar dfdq(const scalar q) const
    {
        if (q < 1) return -3*q + 2.25*q*q;
        if (q < 2) { const scalar s = 2 - q; return -0.75*s*s; }
        return 0;
    }

    virtual scalar d2fdq2(const scalar q) const
    {
        if (q < 1) return -3 + 4.5*q;
        if (q < 2) return 1.5*(2 - q);
        return 0;
    }

    virtual scalar sigma() const
    {
        return nDim_ == 2 ? 10.0/(7.0*constant::mathematical::pi) : 1.0/constant::mathematical::pi;
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
