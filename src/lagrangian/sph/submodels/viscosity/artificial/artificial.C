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
    const sphKernelTable& W,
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
            const scalar vr = (s.U[i] - s.U[j]) & rij;
            if (vr >= 0) continue;

            const scalar r2 = magSqr(rij);
            const scalar r = sqrt(r2);
            const scalar hij = 0.5*(s.h[i] + s.h[j]);
            const scalar mu = hij*vr/(r2 + 0.01*hij*hij);
            const scalar Pi =
                (-alpha_*c0*mu + beta_*mu*mu)/(0.5*(s.rho[i] + s.rho[j]));
            ai -= s.m[j]*Pi*W.dWdr(r, hij)/r*rij;
        }
        a[i] += ai;
    }
}
