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
    Foam::smoothingLengthModels::gradH

Description
    Conservative variable smoothing length (Springel & Hernquist 2002;
    Price 2012, sec. 2.4): h_i = eta (m_i/rho_i)^(1/d) with rho_i = sum_j
    m_j W(r_ij, h_i) (own h), solved by Newton steps on f(h) = rho(h) -
    m (eta/h)^d from the last h until max |dh|/h < `tolerance`. The
    pressure force carries the grad-h factors
        Omega_i = 1 + h_i/(d rho_i) sum_j m_j dW(r_ij, h_i)/dh_i,
        a_i = -sum_j m_j [p_i/(Omega_i rho_i^2) grad W_ij(h_i)
                        + p_j/(Omega_j rho_j^2) grad W_ij(h_j)],
    from a Lagrangian, so momentum and energy stay exact with h varying. A
    particle held at hMin or hMax gets Omega = 1; walls enter rho_i but not
    drho/dh. Needs `density summation` and the monaghan pressure gradient.

        smoothingLength
        {
            type          gradH;
            h0            0.0019;   // required: the reference of hMin, hMax
            eta           1.3;      // h/dx on a lattice
            hMin          0.000475; // default h0/4
            hMax          0.0076;   // default 4 h0
            tolerance     1e-4;     // on max |dh|/h
            maxIterations 10;       // density passes per step
        }

SourceFiles
    gradH.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModels_gradH_H
#define smoothingLengthModels_gradH_H

#include "smoothingLengthModel.H"

namespace Foam
{
namespace smoothingLengthModels
{

class gradH
:
    public smoothingLengthModel
{
    const scalar h0_;
    const scalar eta_;
    const scalar hMin_, hMax_;
    const scalar tolerance_;
    const label maxIterations_;

    //- Density passes in all calls so far, and calls
    label passes_, calls_;

public:

    TypeName("gradH");

    explicit gradH(const dictionary& dict);

    scalar eta() const { return eta_; }

    //- Mean density passes per step so far
    scalar meanPasses() const { return calls_ ? scalar(passes_)/calls_ : 0; }

    virtual bool conservative() const { return true; }

    virtual void initialise(sphFluidState& s);

    virtual bool correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const densityFunction& density
    );
};

} // End namespace smoothingLengthModels
} // End namespace Foam

#endif
