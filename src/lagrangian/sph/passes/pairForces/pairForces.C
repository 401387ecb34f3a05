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
    { pressureGradientForm::difference, "difference" },
});


namespace
{

using namespace Foam;
using sphPasses::pressureGradientForm;

// The fused loop: pressure (when Pressure) and the viscous Terms, in the
// order viscousTerms lists them, each pair loaded once; Corrected: the
// gradient term by the pair's mean kernel-gradient correction
template
<
    pressureGradientForm P, bool GradH, bool Pressure, bool Corrected,
    class... Terms
>
void pairLoop
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const scalar c0,
    vectorField& a,
    const Terms&... terms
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
              : P == pressureGradientForm::mueller2003
              ? 0.5*(s.p[i] + s.p[j])*invRho[i]*invRho[j]
              : (s.p[j] - s.p[i])*invRho[i]*invRho[j];

            if constexpr (sizeof...(Terms) > 0)
            {
                const viscousPair pair
                {
                    rij, magSqr(rij), 0.5*(s.h[i] + s.h[j]), Ui - s.U[j], g,
                    s.rho[i], s.rho[j], invRho[i], invRho[j], s.m[j],
                    c0, s.nDim
                };
                (terms.add(pair, f, ai), ...);
            }
            if constexpr (Corrected)
            {
                ai -= s.m[j]*f*g*((0.5*(s.L[i] + s.L[j])) & rij);
            }
            else
            {
                ai -= s.m[j]*f*g*rij;
            }
        }
        a[i] += ai;
    }
}


// The loop compiled for the active terms: term I of viscousTerms joins
// the chosen ones if active, then the next
template
<
    pressureGradientForm P, bool GradH, bool Pressure, bool Corrected,
    std::size_t I, class... Chosen
>
void selectTerms
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousTerms& v,
    const scalar c0,
    vectorField& a,
    const Chosen&... chosen
)
{
    if constexpr (I == std::tuple_size<viscousTerms::Terms>::value)
    {
        // Nothing to add without pressure or viscosity
        if (Pressure || sizeof...(Chosen) > 0)
        {
            pairLoop<P, GradH, Pressure, Corrected>(s, W, c0, a, chosen...);
        }
    }
    else
    {
        const auto& term = std::get<I>(v.terms);
        if (term.active())
        {
            selectTerms<P, GradH, Pressure, Corrected, I + 1>(s, W, v, c0, a, chosen..., term);
        }
        else
        {
            selectTerms<P, GradH, Pressure, Corrected, I + 1>(s, W, v, c0, a, chosen...);
        }
    }
}


// ... for the selected pressure form (grad-h has no correction: the
// cloud refuses the two together)
template<bool Pressure, bool Corrected>
void pairLoop
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousTerms& v,
    const scalar c0,
    const pressureGradientForm form,
    const bool gradH,
    vectorField& a
)
{
    if (gradH)
    {
        selectTerms<pressureGradientForm::monaghan, true, Pressure, false, 0>(s, W, v, c0, a);
    }
    else if (form == pressureGradientForm::monaghan)
    {
        selectTerms<pressureGradientForm::monaghan, false, Pressure, Corrected, 0>(s, W, v, c0, a);
    }
    else if (form == pressureGradientForm::mueller2003)
    {
        selectTerms<pressureGradientForm::mueller2003, false, Pressure, Corrected, 0>(s, W, v, c0, a);
    }
    else
    {
        selectTerms<pressureGradientForm::difference, false, Pressure, Corrected, 0>(s, W, v, c0, a);
    }
}

} // End anonymous namespace


void Foam::sphPasses::pairForces
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const viscousTerms& v,
    const scalar c0,
    const pressureGradientForm form,
    const bool gradH,
    const bool pressure,
    vectorField& a
)
{
    const bool corrected = s.L.size() >= s.size() && s.size() > 0;
    if (corrected)
    {
        pressure
      ? pairLoop<true, true>(s, W, v, c0, form, gradH, a)
      : pairLoop<false, true>(s, W, v, c0, form, gradH, a);
    }
    else
    {
        pressure
      ? pairLoop<true, false>(s, W, v, c0, form, gradH, a)
      : pairLoop<false, false>(s, W, v, c0, form, gradH, a);
    }
}
