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

#include "pairForces.H"

const Foam::Enum<Foam::sphPasses::pressureGradientForm>
Foam::sphPasses::pressureGradientNames
({
    { pressureGradientForm::monaghan, "monaghan" },
    { pressureGradientForm::mueller2003, "mueller2003" },
});


namespace
{

using namespace Foam;
using sphPasses::pressureGradientForm;

template
<
    pressureGradientForm P, bool Artificial, bool Laminar, bool GradH,
    bool Pressure
>
void pairLoop
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousCoeffs& v,
    const scalar c0,
    vectorField& a
)
{
    const label n = s.size();

    // Per-particle factors once rather than a division per pair; grad-h
    // divides p/rho^2 by Omega
    const scalarField invRho(1/s.rho);
    const scalarField pOverRho2
    (
        GradH ? s.p*sqr(invRho)/s.omega : s.p*sqr(invRho)
    );

    // Dynamic: pair counts vary (free surface, walls), blocks of 256 keep
    // the two threads even at negligible scheduling cost
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        const point xi = s.x[i];
        const vector Ui = s.U[i];
        vector ai(Zero);
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector rij = xi - s.x[j];

            // (dW/dr)/r: the pair's symmetrised one; with grad-h W(h_i)'s
            // (stored) and W(h_j)'s in the pressure term, their mean in
            // the viscous terms
            scalar g = s.gradW[k];
            if constexpr (GradH)
            {
                const scalar r = mag(rij);
                const scalar gj = r > VSMALL ? W.dWdr(r, s.h[j])/r : 0;
                if (Pressure) ai -= s.m[j]*(pOverRho2[i]*g + pOverRho2[j]*gj)*rij;
                g = 0.5*(g + gj);
            }

            // Factor of -m_j grad W_ij: pressure (monaghan conserves
            // momentum; mueller2003 is the seed's eq. 2.14 over rho_i)
            scalar f =
                GradH || !Pressure ? 0
              : P == pressureGradientForm::monaghan
              ? pOverRho2[i] + pOverRho2[j]
              : 0.5*(s.p[i] + s.p[j])*invRho[i]*invRho[j];

            if (Artificial || Laminar)
            {
                const scalar r2 = magSqr(rij);
                const scalar hij = 0.5*(s.h[i] + s.h[j]);
                const vector vij = Ui - s.U[j];
                if (Artificial)
                {
                    f += v.Pi(c0, vij & rij, r2, hij, 0.5*(s.rho[i] + s.rho[j]));
                }
                if (Laminar)
                {
                    ai +=
                        s.m[j]
                       *v.laminarFactor(r2, hij, g, invRho[i] + invRho[j])
                       *vij;
                }
            }
            ai -= s.m[j]*f*g*rij;
        }
        a[i] += ai;
    }
}


// The instantiation for the selected viscosity models
template<pressureGradientForm P, bool GradH, bool Pressure>
void pairLoop
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousCoeffs& v,
    const scalar c0,
    vectorField& a
)
{
    if (v.artificial())
    {
        v.laminar()
      ? pairLoop<P, true, true, GradH, Pressure>(s, W, v, c0, a)
      : pairLoop<P, true, false, GradH, Pressure>(s, W, v, c0, a);
    }
    else if (v.laminar())
    {
        pairLoop<P, false, true, GradH, Pressure>(s, W, v, c0, a);
    }
    else if (Pressure)
    {
        pairLoop<P, false, false, GradH, Pressure>(s, W, v, c0, a);
    }
}


// ... for the selected pressure form
template<bool Pressure>
void pairLoop
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousCoeffs& v,
    const scalar c0,
    const pressureGradientForm form,
    const bool gradH,
    vectorField& a
)
{
    if (gradH)
    {
        pairLoop<pressureGradientForm::monaghan, true, Pressure>(s, W, v, c0, a);
    }
    else if (form == pressureGradientForm::monaghan)
    {
        pairLoop<pressureGradientForm::monaghan, false, Pressure>(s, W, v, c0, a);
    }
    else
    {
        pairLoop<pressureGradientForm::mueller2003, false, Pressure>(s, W, v, c0, a);
    }
}

} // End anonymous namespace


void Foam::sphPasses::pairForces
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousCoeffs& v,
    const scalar c0,
    const pressureGradientForm form,
    const bool gradH,
    const bool pressure,
    vectorField& a
)
{
    pressure
  ? pairLoop<true>(s, W, v, c0, form, gradH, a)
  : pairLoop<false>(s, W, v, c0, form, gradH, a);
}
