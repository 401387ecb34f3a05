#include "sphKernel.H"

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
