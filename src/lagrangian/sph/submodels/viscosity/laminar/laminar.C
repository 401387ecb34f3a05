#include "laminar.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(laminar, 0);
    addToRunTimeSelectionTable(viscosityModel, laminar, dictionary);
}
}


Foam::viscosityModels::laminar::laminar(const dictionary& dict)
:
    viscosityModel(dict),
    nu_(dict.get<scalar>("nu"))
{
    if (nu_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "nu must be >= 0, not " << nu_ << exit(FatalIOError);
    }
}


void Foam::viscosityModels::laminar::addAcceleration
(
    const sphFluidState& s,
    const sphKernelTable&,
    const scalar,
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
            const scalar r2 = magSqr(rij);
            const scalar hij = 0.5*(s.h[i] + s.h[j]);
            // (rho_i + rho_j) nu/(rho_i rho_j) = nu (1/rho_i + 1/rho_j);
            // r_ij . grad W_ij = r^2 gradW
            const scalar coeff =
                s.m[j]*nu_*(1/s.rho[i] + 1/s.rho[j])
               *r2*s.gradW[k]/(r2 + 0.01*hij*hij);
            ai += coeff*(s.U[i] - s.U[j]);
        }
        a[i] += ai;
    }
}
