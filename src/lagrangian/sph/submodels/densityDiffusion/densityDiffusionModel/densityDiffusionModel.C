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

#include "densityDiffusionModel.H"
#include "keywords.H"
#include "selectModel.H"
#include "tensor.H"

namespace Foam
{
    defineTypeNameAndDebug(densityDiffusionModel, 0);
    defineRunTimeSelectionTable(densityDiffusionModel, dictionary);
}


Foam::densityDiffusionModel::densityDiffusionModel
(
    const dictionary& dict,
    const equationOfState& eos
)
:
    delta_(keywords::getOrDefault<scalar>(dict, "delta", 0.1)),
    eos_(eos)
{
    if (delta_ <= 0 || delta_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "delta " << delta_ << " is out of range (0, 1] (0.1 in"
            << " Molteni & Colagrossi 2009 and after)" << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::densityDiffusionModel> Foam::densityDiffusionModel::New
(
    const dictionary& dict,
    const equationOfState& eos
)
{
    // Absent: none (a dictionary without a type is refused by the keyword
    // check, which names the keywords left unread)
    dictionary none;
    none.add("type", word("none"));
    const dictionary& d = keywords::found(dict, "type") ? dict : none;
    return selectModel<densityDiffusionModel>(d, "densityDiffusion", eos);
}


void Foam::densityDiffusionModel::renormalisedGradient
(
    const sphFluidState& s,
    vectorField& G
) const
{
    const label n = s.size();
    G.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        tensor M(Zero);
        vector b(Zero);
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector xij = s.x[i] - s.x[j];
            const scalar Vj = s.m[j]/s.rho[j];
            // grad_i W_ij = gradW x_ij, so grad_i W_ij x_ji = -gradW x_ij x_ij
            M -= Vj*s.gradW[k]*(xij*xij);
            b += Vj*(s.rho[j] - s.rho[i])*s.gradW[k]*xij;
        }
        if (s.emptyDir >= 0)
        {
            M(s.emptyDir, s.emptyDir) = 1;
        }
        // A particle with too few neighbours (a spray droplet) has no
        // usable gradient: it diffuses as molteni
        G[i] = mag(det(M)) > 1e-2 ? (inv(M) & b) : vector::zero;
    }
    // The pair terms read G_j of periodic images too
    s.toGhosts(G);
}


void Foam::densityDiffusionModel::addPairTerms
(
    const sphFluidState& s,
    const vector& g,
    const vectorField& G,
    const bool hydrostatic,
    scalarField& drhodt
) const
{
    const label n = s.size();
    const scalar c0 = eos_.c0();
    const scalar rho0 = eos_.rho0();
    const bool gradient = G.size() >= n;

    // Hydrostatic density of each particle below the fluid's highest point
    // (one equation-of-state call a particle, not a pair): rhoH_ji =
    // rhoH_j - rhoH_i, Fourtakas's pair form to second order in p/B, and
    // exact for a column whose surface is that point
    scalarField rhoH;
    if (hydrostatic)
    {
        scalar top = GREAT;
        for (label i = 0; i < n; ++i) top = min(top, g & s.x[i]);
        reduce(top, minOp<scalar>());
        rhoH.setSize(n);
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            rhoH[i] = eos_.density(rho0*((g & s.x[i]) - top)) - rho0;
        }
        s.toGhosts(rhoH);
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector xij = s.x[i] - s.x[j];
            scalar drho = s.rho[j] - s.rho[i];
            if (hydrostatic)
            {
                drho -= rhoH[j] - rhoH[i];
            }
            // psi_ij . grad_i W_ij with grad_i W_ij = gradW x_ij, x_ji = -x_ij
            scalar psiGradW = -2*drho*s.gradW[k];
            if (gradient)
            {
                psiGradW -= s.gradW[k]*((G[i] + G[j]) & xij);
            }
            sum += 0.5*(s.h[i] + s.h[j])*s.m[j]/s.rho[j]*psiGradW;
        }
        drhodt[i] += delta_*c0*sum;
    }
}
