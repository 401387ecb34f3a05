/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Smoothing-length models: adaptiveDensity's mean densities and lambda
    against hand-computed values, h from a pilot density, intervals, clamps
    and bad input; gradH's Newton solution of h = eta (m/rho)^(1/d) and its
    Omega on a lattice summed independently.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "adaptiveDensity.H"
#include "gradH.H"
#include "sphKernel.H"
#include "sphKernelTable.H"
#include "IStringStream.H"

using namespace Foam;
using adaptive = smoothingLengthModels::adaptiveDensity;

namespace
{

dictionary dict(const char* text)
{
    IStringStream is(text);
    return dictionary(is);
}

scalarField field(std::initializer_list<scalar> values)
{
    return scalarField(List<scalar>(values));
}

} // End anonymous namespace


TEST(adaptiveDensity, meanDensities)
{
    const scalarField rho(field({1, 4, 16, 2, 8}));
    // Geometric: exp(mean log) = (1*4*16*2*8)^(1/5) = 4; arithmetic 31/5
    EXPECT_NEAR(adaptive::meanDensity(rho, adaptive::meanType::geometric, 0), 4, 1e-12);
    EXPECT_NEAR(adaptive::meanDensity(rho, adaptive::meanType::arithmetic, 0), 6.2, 1e-12);
    // Trim 0.2 of 5: drop 1 and 16 -> (2 4 8): geometric 4, arithmetic 14/3
    EXPECT_NEAR(adaptive::meanDensity(rho, adaptive::meanType::geometric, 0.2), 4, 1e-12);
    EXPECT_NEAR(adaptive::meanDensity(rho, adaptive::meanType::arithmetic, 0.2), 14.0/3, 1e-12);
}


TEST(adaptiveDensity, lambdaFormula)
{
    const scalarField rho(field({1, 4}));
    // g = 2: lambda = (rho/2)^(-1/2) = sqrt(2), 1/sqrt(2)
    const scalarField l = adaptive::lambda(rho, 0.5, adaptive::meanType::geometric, 0);
    EXPECT_NEAR(l[0], std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(l[1], 1/std::sqrt(2.0), 1e-12);
    // Arithmetic g = 2.5, epsilon 1: 2.5, 0.625
    const scalarField a = adaptive::lambda(rho, 1, adaptive::meanType::arithmetic, 0);
    EXPECT_NEAR(a[0], 2.5, 1e-12);
    EXPECT_NEAR(a[1], 0.625, 1e-12);
    // epsilon 0: the fixed kernel
    const scalarField f = adaptive::lambda(rho, 0, adaptive::meanType::geometric, 0);
    EXPECT_EQ(f[0], 1);
    EXPECT_EQ(f[1], 1);
}


TEST(adaptiveDensity, hFromPilotDensityClampedEveryInterval)
{
    adaptive model(dict("h0 0.01; epsilon 0.5; hMax 0.012; interval 2;"));
    sphFluidState s;
    s.nDim = 2;
    s.h = scalarField(3, 0.02);
    model.initialise(s);
    label pilots = 0;
    scalarField hSeen;
    // The pilot is summed with h0 for every particle
    auto pilot = [&](const smoothingLengthModel::selector&, scalarField*)
    {
        ++pilots;
        hSeen = s.h;
        return tmp<scalarField>(new scalarField(field({1, 4, 16})));
    };
    const autoPtr<sphKernel> k = sphKernel::New(dict("type wendlandC2;"), 2);
    const sphKernelTable W(*k);
    ASSERT_TRUE(model.correct(s, W, pilot));
    EXPECT_EQ(hSeen, scalarField(3, 0.01));
    // g = 4: lambda = 2, 1, 0.5; h = 0.02 clamped to hMax, 0.01, 0.005
    EXPECT_NEAR(s.h[0], 0.012, 1e-15);
    EXPECT_NEAR(s.h[1], 0.01, 1e-15);
    EXPECT_NEAR(s.h[2], 0.005, 1e-15);
    // Step 2 keeps h, step 3 adapts again
    EXPECT_FALSE(model.correct(s, W, pilot));
    EXPECT_TRUE(model.correct(s, W, pilot));
    EXPECT_EQ(pilots, 2);
}


TEST(adaptiveDensity, epsilonDefaultsToOneOverD)
{
    adaptive model(dict("h0 0.01;"));
    sphFluidState s;
    s.nDim = 3;
    model.initialise(s);
    EXPECT_NEAR(model.epsilon(), 1.0/3, 1e-15);
}


TEST(adaptiveDensity, badInput)
{
    for (const char* text :
    {
        "epsilon 0.5;",                 // no h0
        "h0 -1;",
        "h0 0.01; epsilon 1.5;",
        "h0 0.01; trim 0.5;",
        "h0 0.01; hMin 0.02; hMax 0.01;",
        "h0 0.01; interval 0;",
        "h0 0.01; mean harmonic;",
    })
    {
        EXPECT_THROW(adaptive(dict(text)), IOerror) << text;
    }
}


// ************************************************************************* //


// Pair symmetrisation: both forms symmetric in (h_i, h_j) to the bit (so
// pair forces stay antisymmetric), each equal to its definition
TEST(kernelSymmetrisation, bothFormsAreSymmetric)
{
    const autoPtr<sphKernel> k = sphKernel::New(dict("type wendlandC2;"), 2);
    const sphKernelTable mL(*k, sphKernelTable::symmetrisation::meanLength);
    const sphKernelTable mK(*k, sphKernelTable::symmetrisation::meanKernel);
    for (const scalar r : {0.0, 0.003, 0.011, 0.019})
    {
        const scalar hi = 0.005, hj = 0.009;
        EXPECT_EQ(mL.W(r, hi, hj), mL.W(r, hj, hi));
        EXPECT_EQ(mK.W(r, hi, hj), mK.W(r, hj, hi));
        EXPECT_EQ(mL.dWdr(r, hi, hj), mL.dWdr(r, hj, hi));
        EXPECT_EQ(mK.dWdr(r, hi, hj), mK.dWdr(r, hj, hi));
        EXPECT_DOUBLE_EQ(mL.W(r, hi, hj), mL.W(r, 0.007));
        EXPECT_DOUBLE_EQ(mK.W(r, hi, hj), 0.5*(mK.W(r, hi) + mK.W(r, hj)));
        EXPECT_DOUBLE_EQ(mK.dWdr(r, hi, hj), 0.5*(mK.dWdr(r, hi) + mK.dWdr(r, hj)));
    }
    // Past the shorter support only the longer kernel contributes
    EXPECT_EQ(mK.W(0.011, 0.005, 0.005), 0);
    EXPECT_GT(mK.W(0.011, 0.005, 0.009), 0);
}


// The gate: only particles below gate x mean density adapt (and get the
// pilot sum); the rest keep h0
TEST(adaptiveDensity, gateAdaptsOnlyTheSparse)
{
    adaptive model(dict("h0 0.01; epsilon 0.5; gate 0.5;"));
    sphFluidState s;
    s.nDim = 2;
    s.nFluid = 3;
    s.rho = field({1, 4, 16});
    s.h = scalarField(3, 0.03);
    model.initialise(s);
    const autoPtr<sphKernel> k = sphKernel::New(dict("type wendlandC2;"), 2);
    const sphKernelTable W(*k);
    List<bool> asked(3, false);
    auto pilot = [&](const smoothingLengthModel::selector& select, scalarField*)
    {
        EXPECT_TRUE(bool(select));
        forAll(asked, i) asked[i] = select(i);
        return tmp<scalarField>(new scalarField(field({1, 0, 0})));
    };
    ASSERT_TRUE(model.correct(s, W, pilot));
    // Mean of the current densities g = 4: only rho 1 < 0.5 g is sparse
    EXPECT_TRUE(asked[0]);
    EXPECT_FALSE(asked[1]);
    EXPECT_FALSE(asked[2]);
    // h = h0 (1/4)^(-1/2) = 2 h0 there, h0 elsewhere
    EXPECT_NEAR(s.h[0], 0.02, 1e-15);
    EXPECT_EQ(s.h[1], 0.01);
    EXPECT_EQ(s.h[2], 0.01);
}


// gradH's Newton steps on a square lattice of spacing dx, with the density
// summed independently over the lattice: h must end on h = eta (m/rho)^(1/2)
// from a start 30 % off, Omega must match 1 + h/(2 rho) drho/dh by a finite
// difference, and dW/dh must match a difference quotient of the table
TEST(gradH, newtonSolvesTheLatticeRelation)
{
    const scalar dx = 0.01, rho0 = 1000, m = rho0*dx*dx, eta = 1.3;
    const autoPtr<sphKernel> k = sphKernel::New(dict("type cubicSpline;"), 2);
    const sphKernelTable W(*k);

    auto latticeSums = [&](const scalar h, scalar& dRhodh)
    {
        scalar rho = 0;
        dRhodh = 0;
        for (int a = -10; a <= 10; ++a)
        {
            for (int b = -10; b <= 10; ++b)
            {
                const scalar r = dx*std::sqrt(scalar(a*a + b*b));
                rho += m*W.W(r, h);
                dRhodh += m*W.dWdh(r, h);
            }
        }
        return rho;
    };

    for (const scalar r : {0.0, 0.005, 0.013, 0.019})
    {
        const scalar h = 0.01, e = 1e-6;
        // Table interpolation error: 1e-3 of the scale W(0, h)/h of dW/dh
        EXPECT_NEAR(W.dWdh(r, h), (W.W(r, h + e) - W.W(r, h - e))/(2*e), 1e-3*W.W(0, h)/h);
    }

    smoothingLengthModels::gradH model(dict("h0 0.013; eta 1.3; tolerance 1e-10;"));
    sphFluidState s;
    s.nDim = 2;
    s.setSize(1);
    s.m = m;
    s.h = 1.3*eta*dx;
    model.initialise(s);
    auto density = [&](const smoothingLengthModel::selector&, scalarField* dRhodh)
    {
        EXPECT_TRUE(dRhodh);
        tmp<scalarField> rho(new scalarField(1));
        rho.ref()[0] = latticeSums(s.h[0], (*dRhodh)[0]);
        return rho;
    };
    ASSERT_TRUE(model.correct(s, W, density));
    scalar dRhodh;
    const scalar rho = latticeSums(s.h[0], dRhodh);
    EXPECT_NEAR(s.h[0]/(eta*std::sqrt(m/rho)), 1, 1e-9);
    // Converged before the cap of 10 passes (measured 7 to 1e-10: the
    // table's dW/dh differs from its W's slope by ~1e-3, so Newton is
    // quadratic only to there)
    EXPECT_LT(model.meanPasses(), 10);
    // Omega against a central difference of the kernel sum in h (W only,
    // not the model's dW/dh): the table's dW/dh is within ~1e-3 of W's slope
    {
        const scalar h = s.h[0], e = 1e-7*h;
        scalar unused;
        const scalar dRhodhFD =
            (latticeSums(h + e, unused) - latticeSums(h - e, unused))/(2*e);
        const scalar omegaFD = 1 + h/(2*rho)*dRhodhFD;
        Info<< "    gradH: Omega " << s.omega[0] << ", by finite difference "
            << omegaFD << endl;
        EXPECT_NEAR(s.omega[0], omegaFD, 2e-3);
    }
    // On a lattice with h = 1.3 dx the density is close to rho0
    EXPECT_NEAR(rho/rho0, 1, 0.02);
}
