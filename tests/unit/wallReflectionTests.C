/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    wallReflection tests on a one-cell box [0,1]^3 whose six faces are walls:
    a move that stays inside is untouched; a move that leaves is mirrored in
    every wall it crosses (x -> -x below 0, 2 - x above 1) and each crossed
    normal velocity component becomes -e times itself, including moves
    through triangle edges, the face centre and box corners.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "wallReflection.H"
#include "testMesh.H"
#include "testPrint.H"

#include <random>

using namespace Foam;

namespace
{

const scalar e = 0.5;      // restitution
const scalar tol = 1e-7;   // the reflection pushes points ~1e-9 inside

class WallReflectionTest : public testing::Test
{
protected:
    autoPtr<polyMesh> mesh_ = sphTest::boxMesh(vector(1, 1, 1));
    wallReflection walls_{*mesh_, e};

    //- Mirror image inside [0,1]^3 and the reflected velocity, computed here
    static void mirror(point& x, vector& U)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (x[d] < 0) { x[d] = -x[d]; U[d] = -e*U[d]; }
            if (x[d] > 1) { x[d] = 2 - x[d]; U[d] = -e*U[d]; }
        }
    }

    void expectReflected(const point& xOld, const point& xNew0)
    {
        point x = xNew0, xExpect = xNew0;
        vector U = xNew0 - xOld, UExpect = U;
        mirror(xExpect, UExpect);
        const bool hit = walls_.constrain(xOld, x, U);
        EXPECT_EQ(hit, xExpect != xNew0) << xOld << " -> " << xNew0;
        EXPECT_LT(mag(x - xExpect), tol) << xOld << " -> " << xNew0 << " gave " << x;
        EXPECT_LT(mag(U - UExpect), tol) << xOld << " -> " << xNew0 << " gave U " << U;
    }
};

} // End anonymous namespace


TEST_F(WallReflectionTest, FourTrianglesPerQuad)
{
    EXPECT_EQ(walls_.nTriangles(), 6*4);
}


TEST_F(WallReflectionTest, InsideMoveUntouched)
{
    point x(0.7, 0.6, 0.2);
    vector U(1, 2, 3);
    EXPECT_FALSE(walls_.constrain(point(0.5, 0.5, 0.5), x, U));
    EXPECT_EQ(x, point(0.7, 0.6, 0.2));
    EXPECT_EQ(U, vector(1, 2, 3));
}


TEST_F(WallReflectionTest, SingleWalls)
{
    expectReflected(point(0.5, 0.3, 0.4), point(1.2, 0.35, 0.4));   // x = 1
    expectReflected(point(0.5, 0.3, 0.4), point(0.45, -0.1, 0.5));  // y = 0
    expectReflected(point(0.5, 0.5, 0.5), point(-0.3, 0.5, 0.5));   // face centre
    expectReflected(point(0.5, 0.5, 0.5), point(0.02, 0.02, 1.5));  // diagonal edge
    expectReflected(point(0.25, 0.25, 0.5), point(0.25, 0.25, 1.1));// diagonal edge
}


TEST_F(WallReflectionTest, Corners)
{
    expectReflected(point(0.8, 0.9, 0.5), point(1.3, 1.2, 0.5));    // two walls
    expectReflected(point(0.8, 0.8, 0.8), point(1.1, 1.2, 1.15));   // three walls
    expectReflected(point(0.2, 0.1, 0.5), point(-0.1, -0.2, 0.5));
}


TEST_F(WallReflectionTest, RandomMovesEndInsideAtTheMirrorImage)
{
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0.01, 0.99), d(-0.3, 0.3);
    for (int i = 0; i < 5000; ++i)
    {
        const point xOld(u(gen), u(gen), u(gen));
        expectReflected(xOld, xOld + vector(d(gen), d(gen), d(gen)));
        if (HasFailure()) break;
    }
}
