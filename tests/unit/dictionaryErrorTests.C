/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Dictionary error tests: an unknown `type` in every submodel family is a
    Foam::IOerror naming the bad type and the valid ones; missing required
    keywords and invalid values are IOerrors too (main() turns FatalIOError
    into exceptions).
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "sphKernel.H"
#include "testDictionary.H"
#include "equationOfState.H"
#include "viscosityModel.H"
#include "boundaryModel.H"
#include "smoothingLengthModel.H"
#include "sphIntegrator.H"
#include "testMesh.H"

#include <functional>
#include <string>
#include <vector>

using namespace Foam;
using sphUnitTests::dict;
using sphUnitTests::ioErrorOf;

namespace
{

void expectMentions(const std::string& msg, const std::vector<std::string>& words)
{
    for (const auto& w : words)
    {
        EXPECT_NE(msg.find(w), std::string::npos)
            << "message does not mention '" << w << "':\n" << msg;
    }
}

} // End anonymous namespace


// Unknown types: the bad name and (where the family has them) two valid names

TEST(DictionaryErrors, UnknownKernel)
{
    const auto msg = ioErrorOf([]{ sphKernel::New(dict("type gaussian;"), 3); });
    expectMentions(msg, {"gaussian", "cubicSpline", "wendlandC2", "mueller2003"});
}

TEST(DictionaryErrors, UnknownEquationOfState)
{
    const auto msg = ioErrorOf
    ([]{ equationOfState::New(dict("type vanDerWaals; rho0 1000; c0 10;")); });
    expectMentions(msg, {"vanDerWaals", "tait", "linear"});
}

TEST(DictionaryErrors, UnknownViscosity)
{
    const auto msg =
        ioErrorOf([]{ viscosityModel::New(dict("type smagorinsky; nu 1;")); });
    expectMentions(msg, {"smagorinsky", "laminar", "artificial", "none"});

    // ... also inside a list of named models
    const auto msgList = ioErrorOf
    ([]{
        viscosityModel::NewList
        (
            dict("water { type laminar; nu 1e-6; } les { type smagorinsky; }")
        );
    });
    expectMentions(msgList, {"smagorinsky", "laminar", "artificial"});
}

TEST(DictionaryErrors, UnknownBoundary)
{
    const autoPtr<polyMesh> mesh = sphTest::boxMesh(vector(1, 1, 1));
    const auto msg =
        ioErrorOf([&]{ boundaryModel::New(dict("type ghostParticles;"), *mesh); });
    expectMentions(msg, {"ghostParticles", "akinci2012", "none"});
}

// The next two families have a single model each: it must be listed
TEST(DictionaryErrors, UnknownSmoothingLength)
{
    const auto msg =
        ioErrorOf([]{ smoothingLengthModel::New(dict("type adaptive;")); });
    expectMentions(msg, {"adaptive", "fixed"});
}

TEST(DictionaryErrors, UnknownIntegrator)
{
    const auto msg =
        ioErrorOf([]{ sphIntegrator::New(dict("type rungeKutta4;")); });
    expectMentions(msg, {"rungeKutta4", "leapfrog"});
}

TEST(DictionaryErrors, MissingType)
{
    expectMentions(ioErrorOf([]{ sphKernel::New(dict(""), 2); }), {"type"});
    expectMentions
    (
        ioErrorOf([]{ equationOfState::New(dict("rho0 1000; c0 10;")); }),
        {"type"}
    );
}


// Missing required keywords

TEST(DictionaryErrors, MissingKeywords)
{
    auto eos = [](const char* t){ return [t]{ equationOfState::New(dict(t)); }; };
    auto visc = [](const char* t){ return [t]{ viscosityModel::New(dict(t)); }; };

    expectMentions(ioErrorOf(eos("type tait; rho0 1000;")), {"c0"});
    expectMentions(ioErrorOf(eos("type tait; c0 10;")), {"rho0"});
    expectMentions(ioErrorOf(eos("type linear; rho0 1000;")), {"c0"});
    expectMentions(ioErrorOf(visc("type artificial; beta 0.1;")), {"alpha"});
    expectMentions(ioErrorOf(visc("type laminar;")), {"nu"});
}


// Invalid values

TEST(DictionaryErrors, InvalidValues)
{
    auto eos = [](const char* t){ return [t]{ equationOfState::New(dict(t)); }; };
    auto visc = [](const char* t){ return [t]{ viscosityModel::New(dict(t)); }; };
    auto integ = [](const char* t){ return [t]{ sphIntegrator::New(dict(t)); }; };

    // rho0 <= 0
    expectMentions(ioErrorOf(eos("type tait; rho0 0; c0 10;")), {"rho0"});
    expectMentions(ioErrorOf(eos("type tait; rho0 -1000; c0 10;")), {"rho0"});
    expectMentions(ioErrorOf(eos("type linear; rho0 0; k 100;")), {"rho0"});

    // sound speed, stiffness, gamma
    expectMentions(ioErrorOf(eos("type tait; rho0 1000; c0 0;")), {"c0"});
    expectMentions(ioErrorOf(eos("type tait; rho0 1000; c0 -5;")), {"c0"});
    expectMentions(ioErrorOf(eos("type tait; rho0 1000; c0 10; gamma 0.5;")), {"gamma"});
    expectMentions(ioErrorOf(eos("type linear; rho0 1000; k -1;")), {"k"});
    expectMentions(ioErrorOf(eos("type linear; rho0 1000; c0 0;")), {"c0"});

    // negative viscosities
    expectMentions(ioErrorOf(visc("type laminar; nu -1e-6;")), {"nu"});
    expectMentions(ioErrorOf(visc("type artificial; alpha -0.1;")), {"alpha"});
    expectMentions(ioErrorOf(visc("type artificial; alpha 0.1; beta -1;")), {"beta"});

    // time-step factors <= 0
    expectMentions(ioErrorOf(integ("type leapfrog; CFL 0;")), {"CFL"});
    expectMentions(ioErrorOf(integ("type leapfrog; CFL -0.4;")), {"CFL"});
    expectMentions(ioErrorOf(integ("type leapfrog; forceFactor 0;")), {"forceFactor"});
    expectMentions(ioErrorOf(integ("type leapfrog; viscousFactor -1;")), {"viscousFactor"});

    // negative smoothing length; kernel in 1 dimension
    expectMentions
    (
        ioErrorOf([]{ smoothingLengthModel::New(dict("type fixed; h -0.1;")); }),
        {"h"}
    );
    expectMentions
    (
        ioErrorOf([]{ sphKernel::New(dict("type cubicSpline;"), 1); }),
        {"dimensions"}
    );

    // a viscosity list entry that is not a model dictionary
    expectMentions
    (
        ioErrorOf([]{ viscosityModel::NewList(dict("nu 1e-6;")); }),
        {"nu"}
    );
}


// Valid dictionaries construct without error (so the failures above are the
// values' fault, not the test's dictionaries')

TEST(DictionaryErrors, ValidDictionariesConstruct)
{
    const autoPtr<polyMesh> mesh = sphTest::boxMesh(vector(1, 1, 1));
    EXPECT_NO_THROW(sphKernel::New(dict("type cubicSpline;"), 2));
    EXPECT_NO_THROW(equationOfState::New(dict("type tait; rho0 1000; c0 10;")));
    EXPECT_NO_THROW(equationOfState::New(dict("type linear; rho0 1000; k 100;")));
    EXPECT_NO_THROW(viscosityModel::New(dict("type laminar; nu 0;")));
    EXPECT_NO_THROW(viscosityModel::New(dict("type artificial; alpha 0;")));
    EXPECT_NO_THROW(boundaryModel::New(dict("type none;"), *mesh));
    EXPECT_NO_THROW(smoothingLengthModel::New(dict("type fixed;")));
    EXPECT_NO_THROW(sphIntegrator::New(dict("type leapfrog; CFL 0.2;")));
    EXPECT_EQ(viscosityModel::NewList(dict("type none;")).size(), 0);
    EXPECT_EQ
    (
        viscosityModel::NewList
        (
            dict("a { type laminar; nu 1e-6; } b { type artificial; alpha 0.02; }")
        ).size(),
        2
    );
}
