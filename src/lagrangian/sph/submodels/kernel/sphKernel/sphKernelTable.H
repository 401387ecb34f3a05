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
    Foam::sphKernelTable

Description
    Tabulated copy of a kernel for the hot loops: W, dW/dr and lap W at h = 1
    sampled on q in [0, kappa] (2048 intervals by default) and interpolated
    linearly, then scaled by powers of h: inline, free of virtual calls,
    within dq^2/8 max|f''| of each sampled f (tested: kernelTests.C). Pairs
    see the same table entry from both sides, so pair forces stay exactly
    antisymmetric.

    A pair of lengths h_i, h_j is symmetrised one of two ways (the cloud's
    `kernelSymmetrisation`): meanLength, W(r, (h_i + h_j)/2) (seed eq.
    2.22, the default), or meanKernel, (W(r, h_i) + W(r, h_j))/2 (eq. 2.23).
    Both are symmetric in i and j, which keeps momentum exact.

\*---------------------------------------------------------------------------*/

#ifndef sphKernelTable_H
#define sphKernelTable_H

#include "sphKernel.H"
#include "scalarList.H"
#include "Enum.H"

namespace Foam
{

class sphKernelTable
{
public:

    enum class symmetrisation { meanLength, meanKernel };
    static const Enum<symmetrisation> symmetrisationNames;

private:

    label nDim_;
    symmetrisation pair_;
    scalar dq_, invDq_;
    scalarList W_, dWdr_, lapW_;

    inline scalar lookup(const scalarList& t, const scalar q) const
    {
        const scalar s = q*invDq_;
        const label i = label(s);
        const scalar w = s - i;
        return (1 - w)*t[i] + w*t[i + 1];
    }

    inline scalar invHd(const scalar h) const
    {
        return nDim_ == 2 ? 1/(h*h) : 1/(h*h*h);
    }

public:

    static constexpr scalar kappa = sphKernel::kappa;

    explicit sphKernelTable
    (
        const sphKernel& k,
        const symmetrisation pair = symmetrisation::meanLength,
        const label n = 2048
    )
    :
        nDim_(k.nDim()),
        pair_(pair),
        dq_(kappa/n),
        invDq_(n/kappa),
        W_(n + 2, Zero),
        dWdr_(n + 2, Zero),
        lapW_(n + 2, Zero)
    {
        for (label i = 0; i <= n; ++i)
        {
            // Exactly at the nodes, q = 0 included (self density)
            const scalar q = i*dq_;
            W_[i] = k.W(q, 1);
            dWdr_[i] = k.dWdr(q, 1);
            lapW_[i] = k.lapW(q, 1);
        }
        // Entries past kappa stay zero so q -> kappa interpolates to zero
    }

    label nDim() const { return nDim_; }

    inline scalar W(const scalar r, const scalar h) const
    {
        const scalar q = r/h;
        return q < kappa ? lookup(W_, q)*invHd(h) : 0;
    }

    inline scalar dWdr(const scalar r, const scalar h) const
    {
        const scalar q = r/h;
        return q < kappa ? lookup(dWdr_, q)*invHd(h)/h : 0;
    }

    inline scalar lapW(const scalar r, const scalar h) const
    {
        const scalar q = r/h;
        return q < kappa ? lookup(lapW_, q)*invHd(h)/(h*h) : 0;
    }

    //- dW/dh at fixed r: W = h^-d f(r/h) gives -(d W + r dW/dr)/h (the
    //  grad-h terms' derivative)
    inline scalar dWdh(const scalar r, const scalar h) const
    {
        return -(nDim_*W(r, h) + r*dWdr(r, h))/h;
    }

    symmetrisation pairForm() const { return pair_; }

    //- W of the pair (i, j), symmetrised as chosen
    inline scalar W(const scalar r, const scalar hi, const scalar hj) const
    {
        return
            pair_ == symmetrisation::meanLength
          ? W(r, 0.5*(hi + hj))
          : 0.5*(W(r, hi) + W(r, hj));
    }

    //- dW/dr of the pair (i, j), symmetrised as chosen
    inline scalar dWdr(const scalar r, const scalar hi, const scalar hj) const
    {
        return
            pair_ == symmetrisation::meanLength
          ? dWdr(r, 0.5*(hi + hj))
          : 0.5*(dWdr(r, hi) + dWdr(r, hj));
    }
};

} // End namespace Foam

#endif
