#include "artificial.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(artificial, 0);
    addToRunTimeSelectionTable(viscosityModel, artificial, dictionary);
}
}


Foam::viscosityModels::artificial::artificial(const dictionary& dict)
:
    viscosityModel(dict),
    alpha_(dict.get<scalar>("alpha")),
    beta_(dict.getOrDefault<scalar>("beta", 0))
{
    if (alpha_ < 0 || beta_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "alpha and beta must be >= 0" << exit(FatalIOError);
    }
}


void Foam::viscosityModels::artificial::addAcceleration
(
    const sphFluidState& s,
    const sphKernelTable&,
    const scalar c0,
    vectorField& a
) const
{
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        vector ai(Zero);
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector rij = s.x[i] - s.x[j];
            // Only approaching pairs (v.r < 0); branch-free, as the sign
            // is unpredictable pair to pair
            const scalar vr = min((s.U[i] - s.U[j]) & rij, scalar(0));
            const scalar hij = 0.5*(s.h[i] + s.h[j]);
            const scalar mu = hij*vr/(magSqr(rij) + 0.01*hij*hij);
            const scalar Pi =
                (-alpha_*c0*mu + beta_*mu*mu)/(0.5*(s.rho[i] + s.rho[j]));
            ai -= s.m[j]*Pi*s.gradW[k]*rij;
        }
        a[i] += ai;
    }
}
