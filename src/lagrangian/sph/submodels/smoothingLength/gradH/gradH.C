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

#include "gradH.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace smoothingLengthModels
{
    defineTypeNameAndDebug(gradH, 0);
    addToRunTimeSelectionTable(smoothingLengthModel, gradH, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::smoothingLengthModels::gradH::gradH(const dictionary& dict)
:
    smoothingLengthModel(dict),
    h0_(keywords::get<scalar>(dict, "h0")),
    eta_(keywords::getOrDefault<scalar>(dict, "eta", 1.3)),
    hMin_(keywords::getOrDefault<scalar>(dict, "hMin", 0.25*h0_)),
    hMax_(keywords::getOrDefault<scalar>(dict, "hMax", 4*h0_)),
    tolerance_(keywords::getOrDefault<scalar>(dict, "tolerance", 1e-4)),
    maxIterations_(keywords::getOrDefault<label>(dict, "maxIterations", 10)),
    passes_(0),
    calls_(0)
{
    auto fail = [&](const char* what)
    {
        FatalIOErrorInFunction(dict) << what << exit(FatalIOError);
    };
    if (h0_ <= 0) fail("h0 must be positive");
    if (eta_ <= 0) fail("eta must be positive (h/dx on a lattice, default 1.3)");
    if (hMin_ <= 0 || hMax_ < hMin_) fail("need 0 < hMin <= hMax");
    if (tolerance_ <= 0) fail("tolerance must be positive");
    if (maxIterations_ < 1) fail("maxIterations must be >= 1");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::smoothingLengthModels::gradH::initialise(sphFluidState& s)
{
    // A fresh seed's h is the Newton start; a restart's h is already solved
    s.h = min(max(s.h, hMin_), hMax_);
    s.omega.setSize(s.size(), 1);
}


bool Foam::smoothingLengthModels::gradH::correct
(
    sphFluidState& s,
    const sphKernelTable&,
    const densityFunction& density
)
{
    const label n = s.size();
    const label d = s.nDim;
    const scalar etaD = Foam::pow(eta_, d);
    scalarField dRhodh(n);
    s.omega.setSize(n, 1);
    ++calls_;
    for (label iter = 0; iter < maxIterations_; ++iter)
    {
        // The cloud may re-sort before summing: index s only after this
        const tmp<scalarField> trho = density(selector(), &dRhodh);
        const scalarField& rho = trho();
        ++passes_;
        scalar change = 0;
        #pragma omp parallel for schedule(static) reduction(max:change)
        for (label i = 0; i < n; ++i)
        {
            const scalar h = s.h[i];
            const scalar rhoH = s.m[i]*etaD/Foam::pow(h, d);
            const scalar dfdh = dRhodh[i] + d*rhoH/h;

            // Newton where f is increasing (it is, unless nearly alone);
            // else the fixed point h = eta (m/rho)^(1/d). Steps limited to
            // a factor 1.5 either way so a far start cannot overshoot
            scalar hNew =
                dfdh > 0
              ? h - (rho[i] - rhoH)/dfdh
              : eta_*Foam::pow(s.m[i]/rho[i], 1.0/d);
            hNew = min(max(hNew, h/1.5), 1.5*h);
            hNew = min(max(hNew, hMin_), hMax_);
            change = max(change, mag(hNew - h)/h);

            // Omega at this pass's sums (within tolerance of the final h);
            // a clamped h does not follow rho: Omega = 1
            const bool clamped = hNew == hMin_ || hNew == hMax_;
            s.omega[i] = clamped ? 1 : 1 + h/(d*rho[i])*dRhodh[i];
            s.h[i] = hNew;
        }
        if (change < tolerance_) break;
    }
    return true;
}


// ************************************************************************* //
