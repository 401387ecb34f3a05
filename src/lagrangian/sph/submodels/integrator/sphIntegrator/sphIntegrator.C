#include "sphIntegrator.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(sphIntegrator, 0);
    defineRunTimeSelectionTable(sphIntegrator, dictionary);
}


Foam::sphIntegrator::sphIntegrator(const dictionary& dict)
:
    CFL_(dict.getOrDefault<scalar>("CFL", 0.4)),
    forceFactor_(dict.getOrDefault<scalar>("forceFactor", 0.25)),
    viscousFactor_(dict.getOrDefault<scalar>("viscousFactor", 0.125))
{
    if (CFL_ <= 0 || forceFactor_ <= 0 || viscousFactor_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "CFL, forceFactor and viscousFactor must be positive"
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::sphIntegrator> Foam::sphIntegrator::New
(
    const dictionary& dict
)
{
    return selectModel<sphIntegrator>(dict, "integrator");
}


Foam::scalar Foam::sphIntegrator::maxDeltaT
(
    const sphFluidState& s,
    const scalar c0,
    const scalar nu
) const
{
    scalar hMin = GREAT, v2Max = 0, a2Max = 0;
    const label n = s.size();
    #pragma omp parallel for reduction(min:hMin) reduction(max:v2Max, a2Max)
    for (label i = 0; i < n; ++i)
    {
        hMin = min(hMin, s.h[i]);
        v2Max = max(v2Max, magSqr(s.U[i]));
        a2Max = max(a2Max, magSqr(s.a[i]));
    }
    scalar dt = CFL_*hMin/(c0 + sqrt(v2Max));
    if (a2Max > 0) dt = min(dt, forceFactor_*sqrt(hMin/sqrt(a2Max)));
    if (nu > 0) dt = min(dt, viscousFactor_*hMin*hMin/nu);
    return dt;
}
