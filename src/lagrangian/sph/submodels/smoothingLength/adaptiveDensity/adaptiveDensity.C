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

#include "adaptiveDensity.H"
#include "keywords.H"
#include "readEnum.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include "SubField.H"

namespace Foam
{
namespace smoothingLengthModels
{
    defineTypeNameAndDebug(adaptiveDensity, 0);
    addToRunTimeSelectionTable(smoothingLengthModel, adaptiveDensity, dictionary);
}
}


const Foam::Enum<Foam::smoothingLengthModels::adaptiveDensity::meanType>
Foam::smoothingLengthModels::adaptiveDensity::meanTypeNames
({
    { meanType::geometric, "geometric" },
    { meanType::arithmetic, "arithmetic" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::smoothingLengthModels::adaptiveDensity::adaptiveDensity
(
    const dictionary& dict
)
:
    smoothingLengthModel(dict),
    h0_(keywords::get<scalar>(dict, "h0")),
    epsilon_(keywords::getOrDefault<scalar>(dict, "epsilon", -1)),
    mean_(readEnum(meanTypeNames, "mean", dict, meanType::geometric)),
    trim_(keywords::getOrDefault<scalar>(dict, "trim", 0)),
    hMin_(keywords::getOrDefault<scalar>(dict, "hMin", 0.25*h0_)),
    hMax_(keywords::getOrDefault<scalar>(dict, "hMax", 4*h0_)),
    interval_(keywords::getOrDefault<label>(dict, "interval", 1)),
    gate_(keywords::getOrDefault<scalar>(dict, "gate", 0)),
    calls_(0)
{
    auto fail = [&](const char* what)
    {
        FatalIOErrorInFunction(dict) << what << exit(FatalIOError);
    };
    if (h0_ <= 0) fail("h0 must be positive");
    if (keywords::found(dict, "epsilon") && (epsilon_ < 0 || epsilon_ > 1))
    {
        fail("epsilon must be in [0, 1] (default 1/d)");
    }
    if (trim_ < 0 || trim_ >= 0.5) fail("trim must be in [0, 0.5)");
    if (hMin_ <= 0 || hMax_ < hMin_) fail("need 0 < hMin <= hMax");
    if (interval_ < 1) fail("interval must be >= 1 (steps between adaptations)");
    if (gate_ < 0) fail("gate must be >= 0 (0: adapt everywhere)");
    if (trim_ > 0 && Pstream::parRun())
    {
        fail("trim > 0 in a parallel run: the trimmed mean needs a global sort (valid with -parallel: trim 0)");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::smoothingLengthModels::adaptiveDensity::meanDensity
(
    const scalarField& rho,
    const meanType mean,
    const scalar trim
)
{
    // Trimmed: drop the lowest and highest trim fractions
    std::vector<scalar> r(rho.begin(), rho.end());
    const label n = r.size();
    const label cut = label(trim*n);
    if (cut > 0)
    {
        std::sort(r.begin(), r.end());
    }
    scalar sum = 0;
    for (label i = cut; i < n - cut; ++i)
    {
        sum += mean == meanType::geometric ? Foam::log(r[i]) : r[i];
    }
    // Over every processor's particles (trim is 0 in parallel)
    const scalar avg =
        returnReduce(sum, sumOp<scalar>())
       /max(returnReduce(n - 2*cut, sumOp<label>()), label(1));
    return mean == meanType::geometric ? Foam::exp(avg) : avg;
}


Foam::tmp<Foam::scalarField>
Foam::smoothingLengthModels::adaptiveDensity::lambda
(
    const scalarField& rho,
    const scalar epsilon,
    const meanType mean,
    const scalar trim
)
{
    const scalar g = meanDensity(rho, mean, trim);
    return pow(rho/g, -epsilon);
}


void Foam::smoothingLengthModels::adaptiveDensity::initialise(sphFluidState& s)
{
    if (epsilon_ < 0) epsilon_ = 1.0/s.nDim;
    calls_ = 0;
}


bool Foam::smoothingLengthModels::adaptiveDensity::correct
(
    sphFluidState& s,
    const sphKernelTable&,
    const densityFunction& density
)
{
    if (calls_++ % interval_) return false;

    if (gate_ > 0 && gMin(SubList<scalar>(s.rho, s.size())) > 0)
    {
        // Only where the density is below gate times the mean: the bulk
        // keeps h0 and costs no pilot sum
        const scalar g = meanDensity(scalarField(SubField<scalar>(s.rho, s.size())), mean_, trim_);
        const scalar rhoGate = gate_*g;
        const selector sparse = [&s, rhoGate](label i) { return s.rho[i] < rhoGate; };
        s.h = h0_;
        const tmp<scalarField> trho = density(sparse, nullptr);
        const scalarField& rhoPilot = trho();
        for (label i = 0; i < s.size(); ++i)
        {
            if (sparse(i))
            {
                s.h[i] = min(max(h0_*Foam::pow(rhoPilot[i]/g, -epsilon_), hMin_), hMax_);
            }
        }
        return true;
    }

    // Pilot density with one length for all (eq. 2.19)
    s.h = h0_;
    const tmp<scalarField> rhoPilot = density(selector(), nullptr);
    s.h = min(max(h0_*lambda(rhoPilot(), epsilon_, mean_, trim_), hMin_), hMax_);
    return true;
}


// ************************************************************************* //
