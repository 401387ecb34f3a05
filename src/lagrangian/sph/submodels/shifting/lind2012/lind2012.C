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

#include "lind2012.H"
#include "keywords.H"
#include "boundaryModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace shiftingModels
{
    defineTypeNameAndDebug(lind2012, 0);
    addToRunTimeSelectionTable(shiftingModel, lind2012, dictionary);
}
}


Foam::shiftingModels::lind2012::lind2012(const dictionary& dict)
:
    shiftingModel(dict),
    A_(keywords::getOrDefault<scalar>(dict, "A", 2)),
    R_(keywords::getOrDefault<scalar>(dict, "R", 0.2)),
    n_(keywords::getOrDefault<label>(dict, "n", 4)),
    surface_(keywords::getOrDefault<scalar>(dict, "surface", 0.95)),
    maxShift_(keywords::getOrDefault<scalar>(dict, "maxShift", 0.1))
{
    if (!(A_ > 0) || A_ > 10 || R_ < 0 || R_ > 1 || n_ < 1 || n_ > 8)
    {
        FatalIOErrorInFunction(dict)
            << "A " << A_ << ", R " << R_ << ", n " << n_ << ": give A in"
            << " (0, 10] (default 2; Skillen et al. 2013 used 1-6), R in"
            << " [0, 1] (0.2) and n in [1, 8] (4)" << exit(FatalIOError);
    }
    if (surface_ < 0 || surface_ > 1 || !(maxShift_ > 0) || maxShift_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "surface " << surface_ << " must be in [0, 1] (default 0.95:"
            << " the kernel sum below which a particle is at the free surface)"
            << " and maxShift " << maxShift_ << " in (0, 1] (default 0.1 h)"
            << exit(FatalIOError);
    }
}


void Foam::shiftingModels::lind2012::shifts
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const scalar dt,
    const scalar rho0,
    const bool walls,
    vectorField& dr
) const
{
    const label n = s.size();
    const label d = s.nDim;
    dr.setSize(n);
    dr = Zero;
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        const scalar hi = s.h[i];
        // W at the particle spacing, the R term's reference
        const scalar dp = Foam::pow(s.m[i]/rho0, 1.0/d);
        const scalar Wdp = W.W(dp, hi);
        vector gradC(Zero);
        scalar sumW = s.m[i]/s.rho[i]*W.W(0, hi);
        auto add = [&](const scalar V, const scalar Wij, const vector& gradWij)
        {
            sumW += V*Wij;
            const scalar w = Wij/Wdp;
            scalar wn = w;
            for (label k = 1; k < n_; ++k) wn *= w;
            gradC += V*(1 + R_*wn)*gradWij;
        };
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector rij = s.x[i] - s.x[j];
            add(s.m[j]/s.rho[j], W.W(mag(rij), hi, s.h[j]), s.gradW[k]*rij);
        }
        if (walls)
        {
            boundaryModel::forWallPairs
            (
                s, i,
                [&](label b, const vector& rib, scalar r, scalar h, scalar hb)
                {
                    if (r > VSMALL) add(s.mb[b]/rho0, W.W(r, h, hb), W.dWdr(r, h, hb)/r*rib);
                }
            );
        }
        if (sumW < surface_) continue;
        vector shift = -A_*hi*mag(s.U[i])*dt*gradC;
        const scalar cap = maxShift_*hi;
        if (mag(shift) > cap) shift *= cap/mag(shift);
        if (s.emptyDir >= 0) shift[s.emptyDir] = 0;
        dr[i] = shift;
    }
}


void Foam::shiftingModels::lind2012::describe(Ostream& os) const
{
    os  << "    shifting lind2012: A " << A_ << ", R " << R_ << ", n " << n_
        << ", surface " << surface_ << ", maxShift " << maxShift_ << endl;
}
