/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Equation-of-state tests: tait and linear p(rho) against the formulas
    evaluated here, c0(), linear given k or c0, and the negative-pressure
    clamp of correct().
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "equationOfState.H"

#include <cmath>

using namespace Foam;

namespace
{

autoPtr<equationOfState> makeEos(const word& type, const dictionary& extra)
{
    dictionary d(extra);
    d.add("type", type);
    return equationOfState::New(d);
}

dictionary entries(std::initializer_list<std::pair<const char*, double>> kv)
{
    dictionary d;
    for (const auto& e : kv) d.add(word(e.first), e.second);
    return d;
}

const double densities[] = {900, 990, 999.9, 1000, 1000.1, 1010, 1100, 1500};

scalarField densityField()
{
    scalarField rho(0);
    for (const double r : densities) rho.append(r);
    return rho;
}

} // End anonymous namespace


TEST(EquationOfState, TaitDefaultGamma7)
{
    const double rho0 = 1000, c0 = 20, B = rho0*c0*c0/7;
    const auto eos = makeEos("tait", entries({{"rho0", rho0}, {"c0", c0}}));
    EXPECT_DOUBLE_EQ(eos->rho0(), rho0);
    EXPECT_DOUBLE_EQ(eos->c0(), c0);
    EXPECT_EQ(eos->pressure(rho0), 0);
    for (const double rho : densities)
    {
        EXPECT_NEAR(eos->pressure(rho), B*(std::pow(rho/rho0, 7) - 1), 1e-12*B)
            << "rho = " << rho;
    }
}


TEST(EquationOfState, TaitOtherGamma)
{
    for (const double gamma : {1.0, 1.4, 3.0, 7.5})
    {
        const double rho0 = 1.2, c0 = 340, B = rho0*c0*c0/gamma;
        const auto eos = makeEos
        (
            "tait", entries({{"rho0", rho0}, {"c0", c0}, {"gamma", gamma}})
        );
        EXPECT_DOUBLE_EQ(eos->c0(), c0);
        for (const double s : {0.5, 0.99, 1.0, 1.01, 2.0})
        {
            const double rho = s*rho0;
            EXPECT_NEAR(eos->pressure(rho), B*(std::pow(s, gamma) - 1), 1e-12*B)
                << "gamma = " << gamma << ", rho/rho0 = " << s;
        }
    }
}


TEST(EquationOfState, LinearWithK)
{
    const double rho0 = 1000, k = 2.5e4;
    const auto eos = makeEos("linear", entries({{"rho0", rho0}, {"k", k}}));
    EXPECT_DOUBLE_EQ(eos->c0(), std::sqrt(k));
    for (const double rho : densities)
    {
        EXPECT_NEAR(eos->pressure(rho), k*(rho - rho0), 1e-12*k*rho0);
    }
}


TEST(EquationOfState, LinearWithC0EqualsLinearWithKIsC0Squared)
{
    const double rho0 = 998, c0 = 35;
    const auto withC0 = makeEos("linear", entries({{"rho0", rho0}, {"c0", c0}}));
    const auto withK =
        makeEos("linear", entries({{"rho0", rho0}, {"k", c0*c0}}));
    EXPECT_DOUBLE_EQ(withC0->c0(), c0);
    for (const double rho : densities)
    {
        EXPECT_NEAR(withC0->pressure(rho), c0*c0*(rho - rho0), 1e-12*c0*c0*rho0);
        EXPECT_DOUBLE_EQ(withC0->pressure(rho), withK->pressure(rho));
    }
}


TEST(EquationOfState, CorrectClampsNegativePressureByDefault)
{
    const double rho0 = 1000, c0 = 20, B = rho0*c0*c0/7;
    const scalarField rho(densityField());
    scalarField p(rho.size(), -123);
    for (const bool clampGiven : {false, true})
    {
        dictionary d(entries({{"rho0", rho0}, {"c0", c0}}));
        if (clampGiven) d.add("clampNegativePressure", true);
        makeEos("tait", d)->correct(rho, p);
        forAll(rho, i)
        {
            const double expect = std::max(B*(std::pow(rho[i]/rho0, 7) - 1), 0.0);
            EXPECT_GE(p[i], 0);
            EXPECT_NEAR(p[i], expect, 1e-12*B) << "rho = " << rho[i];
        }
    }
}


TEST(EquationOfState, CorrectKeepsNegativePressureWhenAsked)
{
    const double rho0 = 1000, k = 400;
    dictionary d(entries({{"rho0", rho0}, {"k", k}}));
    d.add("clampNegativePressure", false);
    const auto eos = makeEos("linear", d);
    const scalarField rho(densityField());
    scalarField p(rho.size(), -123);
    eos->correct(rho, p);
    forAll(rho, i)
    {
        EXPECT_NEAR(p[i], k*(rho[i] - rho0), 1e-12*k*rho0) << "rho = " << rho[i];
    }
    EXPECT_LT(p[0], 0);
}


TEST(EquationOfState, DensityInvertsPressure)
{
    const auto tait = makeEos("tait", entries({{"rho0", 1000}, {"c0", 20}}));
    const auto tait3 =
        makeEos("tait", entries({{"rho0", 1000}, {"c0", 20}, {"gamma", 3}}));
    const auto lin = makeEos("linear", entries({{"rho0", 1000}, {"k", 400}}));
    for (const auto* eos : {&tait, &tait3, &lin})
    {
        for (const double rho : densities)
        {
            EXPECT_NEAR((*eos)->density((*eos)->pressure(rho)), rho, 1e-10*rho);
        }
    }
}
