/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    surfaceCheck (src/skeleton/surfaceCheck) on hand-made meshes: a cube
    passes; two overlapping cubes, a cube with its top pushed through its
    bottom (self-intersecting) and a cube inside a cube are refused; two
    disjoint cubes pass where disjoint shells are allowed and are refused
    where one shell is. Through skeletonModel (skeletons and key frames) the
    refusal is a FatalIOError naming the file and keyword. Meshes from
    targetShape pass.

    SPH_SURFACE_CHECK="a.stl b.stl ..." sphUnitTests --gtest_filter=surfaceCheck.files
    checks those files and prints the time the check takes on each.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "surfaceCheck.H"
#include "testDictionary.H"
#include "targetSurface.H"
#include "targetShape.H"
#include "skeletonModel.H"
#include "skeletonSequence.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "IStringStream.H"
#include "clockTime.H"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>
#include <unistd.h>

using namespace Foam;
using sphUnitTests::dict;
using sphUnitTests::ioErrorOf;

namespace
{

struct soup
{
    std::vector<std::array<double, 3>> points;
    std::vector<std::array<int, 3>> triangles;

    //- The outward-oriented cube [lo, hi]^3, 12 triangles
    soup& cube(const std::array<double, 3>& lo, const std::array<double, 3>& hi)
    {
        const int o = points.size();
        for (int k = 0; k < 8; ++k)
        {
            points.push_back
            ({
                (k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]
            });
        }
        // Quads (outward), corner bits: x 1, y 2, z 4
        const int q[6][4] =
        {
            {0, 2, 3, 1}, {4, 5, 7, 6},     // z = lo, z = hi
            {0, 1, 5, 4}, {2, 6, 7, 3},     // y = lo, y = hi
            {0, 4, 6, 2}, {1, 3, 7, 5}      // x = lo, x = hi
        };
        for (const auto& f : q)
        {
            triangles.push_back({o + f[0], o + f[1], o + f[2]});
            triangles.push_back({o + f[0], o + f[2], o + f[3]});
        }
        return *this;
    }

    //- The unit cube whose top is a fan round its centre, that centre
    //  pushed down through the bottom to z = -0.5
    soup& dentedCube()
    {
        cube({0, 0, 0}, {1, 1, 1});
        // Replace the top's two triangles (indices 2 and 3) by a fan
        triangles.erase(triangles.begin() + 2, triangles.begin() + 4);
        const int c = points.size();
        points.push_back({0.5, 0.5, -0.5});
        const int ring[4] = {4, 5, 7, 6};
        for (int k = 0; k < 4; ++k)
        {
            triangles.push_back({ring[k], ring[(k + 1) % 4], c});
        }
        return *this;
    }

    void write(const fileName& file) const
    {
        OFstream os(file);
        os  << "OFF\n" << label(points.size()) << ' ' << label(triangles.size()) << " 0\n";
        for (const auto& p : points) os << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        for (const auto& t : triangles) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }
};


class surfaceChecks : public ::testing::Test
{
protected:

    static fileName dir_;

    static void SetUpTestSuite()
    {
        char tmpl[] = "/tmp/surfaceCheckTests.XXXXXX";
        dir_ = fileName(mkdtemp(tmpl));
        soup().cube({0, 0, 0}, {1, 1, 1}).write(dir_/"cube.off");
        soup().cube({0, 0, 0}, {1, 1, 1}).cube({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5})
            .write(dir_/"overlapping.off");
        soup().dentedCube().write(dir_/"dented.off");
        soup().cube({0, 0, 0}, {1, 1, 1}).cube({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75})
            .write(dir_/"nested.off");
        soup().cube({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75}).cube({0, 0, 0}, {1, 1, 1})
            .write(dir_/"nestedInnerFirst.off");
        soup().cube({0, 0, 0}, {1, 1, 1}).cube({2, 0, 0}, {3, 1, 1})
            .write(dir_/"disjoint.off");
        // Two cubes inside a third
        soup().cube({0, 0, 0}, {1, 1, 1}).cube({2, 2, 2}, {3, 3, 3}).cube({-1, -1, -1}, {4, 4, 4})
            .write(dir_/"threeNested.off");
        targetShape::New(dict("type sphere; centre (0 0 0); radius 1;"))
            ->writeSTL(0.08, dir_/"sphere.stl");
        targetShape::New
        (
            dict
            (
                "type union; shapes ("
                "{ type sphere; centre (-1.5 0 0); radius 1; }"
                "{ type sphere; centre (1.5 0 0); radius 1; });"
            )
        )->writeSTL(0.08, dir_/"twoSpheres.stl");
        targetShape::New
        (
            dict
            (
                "type union; shapes ("
                "{ type torus; centre (-0.9 0 0); axis (0 1 0); R 1; r 0.3; }"
                "{ type torus; centre (0.9 0 0); axis (0 1 0); R 1; r 0.3; });"
            )
        )->writeSTL(0.08, dir_/"genus2.stl");
        // Disjoint pieces, one in the other's bounding box: a ball in a ring's hole
        targetShape::New
        (
            dict
            (
                "type union; shapes ("
                "{ type torus; centre (0 0 0); axis (0 0 1); R 1; r 0.3; }"
                "{ type sphere; centre (0 0 0); radius 0.3; });"
            )
        )->writeSTL(0.08, dir_/"ringAndBall.stl");
    }

    static void TearDownTestSuite() { rmDir(dir_); }

    static std::string problem(const word& name, const surfaceCheck::shells allowed)
    {
        const targetSurface s(dir_/name, dictionary(), "surface");
        return surfaceCheck::problem(s, allowed);
    }
};

fileName surfaceChecks::dir_;

#define EXPECT_HAS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) \
        << "'" << part << "' not in: " << text

} // End anonymous namespace


TEST_F(surfaceChecks, cubePasses)
{
    EXPECT_EQ(problem("cube.off", surfaceCheck::oneShell), "");
    EXPECT_EQ(problem("cube.off", surfaceCheck::disjointShells), "");
}


TEST_F(surfaceChecks, overlappingCubesAreRefused)
{
    for (const auto allowed : {surfaceCheck::oneShell, surfaceCheck::disjointShells})
    {
        const std::string why = problem("overlapping.off", allowed);
        EXPECT_HAS(why, "shells 0 and 1 intersect (triangles ");
        EXPECT_HAS(why, "join them into one closed surface");
        // The point given lies on both cubes
        std::istringstream at(why.substr(why.find("at point (") + 10));
        double p[3];
        at >> p[0] >> p[1] >> p[2];
        for (const double lo : {0.0, 0.5})
        {
            double gap = 1;
            for (int d = 0; d < 3; ++d)
            {
                EXPECT_GE(p[d], lo - 1e-12) << why;
                EXPECT_LE(p[d], lo + 1 + 1e-12) << why;
                gap = std::min(gap, std::min(p[d] - lo, lo + 1 - p[d]));
            }
            EXPECT_LT(gap, 1e-12) << "not on the cube at " << lo << ": " << why;
        }
    }
}


TEST_F(surfaceChecks, faceThroughTheOppositeFaceSelfIntersects)
{
    const std::string why = problem("dented.off", surfaceCheck::disjointShells);
    EXPECT_HAS(why, "it self-intersects: ");
    EXPECT_HAS(why, "of shell 0 cross");
    EXPECT_HAS(why, "at point (");
    EXPECT_HAS(why, "repair the mesh");
}


TEST_F(surfaceChecks, cubeInsideACubeIsRefused)
{
    const std::string why = problem("nested.off", surfaceCheck::disjointShells);
    EXPECT_HAS(why, "shell 1 lies inside shell 0");
    EXPECT_HAS(why, "remove the inner shell");
    EXPECT_HAS
    (
        problem("nestedInnerFirst.off", surfaceCheck::disjointShells),
        "shell 0 lies inside shell 1"
    );
    EXPECT_HAS
    (
        problem("threeNested.off", surfaceCheck::disjointShells), "lies inside shell 2"
    );
}


TEST_F(surfaceChecks, disjointCubesPassWhereDisjointShellsAreAllowed)
{
    EXPECT_EQ(problem("disjoint.off", surfaceCheck::disjointShells), "");
    const std::string why = problem("disjoint.off", surfaceCheck::oneShell);
    EXPECT_HAS(why, "it has 2 shells");
}


TEST_F(surfaceChecks, targetShapeMeshesPass)
{
    EXPECT_EQ(problem("sphere.stl", surfaceCheck::oneShell), "");
    EXPECT_EQ(problem("genus2.stl", surfaceCheck::oneShell), "");
    EXPECT_EQ(problem("twoSpheres.stl", surfaceCheck::disjointShells), "");
    EXPECT_EQ(problem("ringAndBall.stl", surfaceCheck::disjointShells), "");
    EXPECT_HAS(problem("ringAndBall.stl", surfaceCheck::oneShell), "it has 2 shells");
}


// The readers: a skeleton's and a key frame's surface refused with a
// FatalIOError naming the file and the keyword
TEST_F(surfaceChecks, skeletonsAndKeyFramesRefuse)
{
    for (const word name : {"overlapping.off", "dented.off", "nested.off"})
    {
        const std::string msg = ioErrorOf
        (
            [&]()
            {
                skeletonModel::New
                (
                    dict("type reebGraph; surface " + name + "; levels 4;"), dir_
                )->extract();
            }
        );
        EXPECT_HAS(msg, name);
        EXPECT_HAS(msg, "keyword 'surface'");
    }
    const std::string msg = ioErrorOf
    (
        [&]()
        {
            skeletonSequence
            (
                dict
                (
                    "type reebGraph; levels 4; frames ("
                    "{ time 0; surface cube.off; } { time 1; surface overlapping.off; });"
                ),
                dir_
            );
        }
    );
    EXPECT_HAS(msg, "overlapping.off");
    EXPECT_HAS(msg, "intersect");
    // Disjoint pieces are fine: one skeleton piece each
    EXPECT_NO_THROW
    (
        skeletonModel::New(dict("type reebGraph; surface disjoint.off; levels 4;"), dir_)
            ->extract()
    );
}


// Files named in SPH_SURFACE_CHECK: each passes (disjoint shells allowed);
// prints the check's time
TEST(surfaceCheck, files)
{
    const char* env = std::getenv("SPH_SURFACE_CHECK");
    if (!env) GTEST_SKIP() << "SPH_SURFACE_CHECK not set";
    std::istringstream is(env);
    std::string file;
    while (is >> file)
    {
        clockTime clock;
        const targetSurface s(file, dictionary(), "surface");
        const double tRead = clock.timeIncrement();
        const std::string why = surfaceCheck::problem(s, surfaceCheck::disjointShells);
        const double tCheck = clock.timeIncrement();
        std::cout << file << ": " << s.nTriangles() << " triangles, "
            << s.nComponents() << " shell(s), read " << tRead << " s, check "
            << tCheck << " s" << (why.empty() ? ", passes" : ": " + why) << std::endl;
        EXPECT_EQ(why, "") << file;
    }
}


// ************************************************************************* //
