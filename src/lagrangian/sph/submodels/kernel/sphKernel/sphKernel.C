/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "sphKernel.H"
#include "sphKernelTable.H"

const Foam::Enum<Foam::sphKernelTable::symmetrisation>
Foam::sphKernelTable::symmetrisationNames
({
    { symmetrisation::meanLength, "meanLength" },
    { symmetrisation::meanKernel, "meanKernel" },
});

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dictionary);
}


Foam::sphKernel::sphKernel(const dictionary& dict, const label nDim)
:
    nDim_(nDim)
{
    if (nDim_ != 2 && nDim_ != 3)
    {
        FatalIOErrorInFunction(dict)
            << "SPH kernels are defined for 2 or 3 dimensions, not " << nDim_
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::sphKernel::W(const scalar r, const scalar h) const
{
    const scalar q = r/h;
    return q < kappa ? sigma()/powInt(h, nDim_)*f(q) : 0;
}


Foam::scalar Foam::sphKernel::dWdr(const scalar r, const scalar h) const
{
    const scalar q = r/h;
    return q < kappa ? sigma()/powInt(h, nDim_ + 1)*dfdq(q) : 0;
}


Foam::scalar Foam::sphKernel::lapW(const scalar r, const scalar h) const
{
    const scalar q = max(r/h, SMALL);
    if (q >= kappa) return 0;
    return
        sigma()/powInt(h, nDim_ + 2)
       *(d2fdq2(q) + (nDim_ - 1)*dfdq(q)/q);
}


Foam::vector Foam::sphKernel::gradW(const vector& rij, const scalar h) const
{
    const scalar r = mag(rij);
    return r > VSMALL ? dWdr(r, h)/r*rij : vector::zero;
}


Foam::scalar Foam::sphKernel::latticeSum(const scalar dx, const scalar h) const
{
    const label n = label(ceil(kappa*h/dx)) + 1;
    const label nk = nDim_ == 3 ? n : 0;
    scalar sum = 0;
    for (label i = -n; i <= n; ++i)
        for (label j = -n; j <= n; ++j)
            for (label k = -nk; k <= nk; ++k)
                sum += W(dx*Foam::sqrt(scalar(i*i + j*j + k*k)), h);
    return sum;
}


Foam::scalar Foam::sphKernel::latticeSpacing
(
    const scalar m,
    const scalar rho0,
    const scalar h
) const
{
    // m = rho0 dx^d/S(dx) with S = latticeSum dx^d close to 1 and slowly
    // varying: a fixed-point iteration converges in a few steps
    const scalar dx0 = pow(m/rho0, 1.0/nDim_);
    scalar dx = dx0;
    for (label iter = 0; iter < 20; ++iter)
    {
        dx = pow(m*latticeSum(dx, h)*powInt(dx, nDim_)/rho0, 1.0/nDim_);
    }
    // A kernel shorter than the spacing (h < dx: a lattice sum far from 1)
    // sends the iteration away (to 79 dx0 at h 0.6 dx0): the plain m/rho0
    // spacing is the better estimate there
    return dx > 0.5*dx0 && dx < 2*dx0 ? dx : dx0;
}
