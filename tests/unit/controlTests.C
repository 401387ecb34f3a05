/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Control: the minimum-cost assignment against brute force over every
    permutation on random small sets; the key-frame matching rule (split,
    merge: every node of both frames used); the path-line control's arc
    length, speed and tangent on a straight path; bad control input; the
    velocity constraint with and without keepForces, against the blend
    written out with the kernel.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "minCostAssignment.H"
#include "testDictionary.H"
#include "controlModel.H"
#include "keyFrameControl.H"
#include "IStringStream.H"
#include "targetShape.H"
#include "OSspecific.H"
#include "targetSurface.H"
#include "sphKernel.H"
#include "mathematicalConstants.H"
#include <unistd.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace Foam;
using sphUnitTests::dict;
using sphUnitTests::ioErrorOf;

namespace
{

//- A side^3 block of fluid particles (only positions, lengths and ids
//  are read), spacing apart along each axis, centred on the origin
sphFluidState blockFluid(const label side, const vector& spacing, const scalar h)
{
    sphFluidState s;
    s.nDim = 3;
    s.setSize(side*side*side);
    const vector offset = 0.5*(side - 1)*spacing;
    forAll(s.x, i)
    {
        const vector ijk(i % side, (i/side) % side, i/(side*side));
        s.x[i] = cmptMultiply(spacing, ijk) - offset;
        s.h[i] = h;
        s.id[i] = i;
    }
    return s;
}

//- Fraction of the samples within some control particle's support kappa h_c
scalar coveredFraction(const pointField& samples, const controlModel& c)
{
    label covered = 0;
    for (const point& p : samples)
    {
        forAll(c.positions(), k)
        {
            if (mag(p - c.positions()[k]) < sphKernel::kappa*c.lengths()[k])
            {
                ++covered;
                break;
            }
        }
    }
    return scalar(covered)/samples.size();
}

} // End anonymous namespace


TEST(minCostAssignment, matchesBruteForce)
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int trial = 0; trial < 50; ++trial)
    {
        const label n = 1 + trial % 5, m = n + trial % 3;
        std::vector<std::vector<scalar>> cost(n, std::vector<scalar>(m));
        for (auto& row : cost) for (auto& c : row) c = u(gen);
        const labelList col = minCostAssignment(cost);

        // Distinct columns
        labelList sorted(col);
        std::sort(sorted.begin(), sorted.end());
        ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
        scalar got = 0;
        forAll(col, r) got += cost[r][col[r]];

        // Brute force: every injective map of n rows into m columns
        std::vector<label> cols(m);
        std::iota(cols.begin(), cols.end(), 0);
        scalar best = 1e30;
        do
        {
            scalar c = 0;
            for (label r = 0; r < n; ++r) c += cost[r][cols[r]];
            best = std::min(best, c);
        } while (std::next_permutation(cols.begin(), cols.end()));
        EXPECT_NEAR(got, best, 1e-12) << "n " << n << " m " << m;
    }
}


// The key-frame matching rule, 3 points to 5 (split) and 5 to 3 (merge):
// max(M, K) tracks, every particle and node used, the larger side once
// each, and the least total squared distance among all such matchings
// (brute force over the 3^5 maps)
TEST(keyFrameControl, splitAndMergeUseEveryNode)
{
    auto line = [](std::initializer_list<scalar> xs)
    {
        pointField p;
        for (const scalar x : xs) p.append(point(x, 0, 0));
        return p;
    };
    const pointField three(line({0, 1, 2})), five(line({-0.1, 0.4, 0.9, 1.5, 2.1}));
    for (const bool split : {true, false})
    {
        const pointField& a = split ? three : five;
        const pointField& b = split ? five : three;
        const List<labelPair> ij = controlModels::keyFrame::matchNodes(a, b);
        ASSERT_EQ(ij.size(), 5);
        labelList useA(a.size(), 0), useB(b.size(), 0);
        scalar cost = 0;
        for (const labelPair& p : ij)
        {
            ++useA[p.first()];
            ++useB[p.second()];
            cost += magSqr(a[p.first()] - b[p.second()]);
        }
        for (const label u : useA) EXPECT_GE(u, 1);
        for (const label u : useB) EXPECT_GE(u, 1);
        // The larger side is used exactly once each
        for (const label u : (split ? useB : useA)) EXPECT_EQ(u, 1);

        // Brute force over every map of the larger side onto the smaller
        // that covers the smaller
        const label nBig = 5, nSmall = 3;
        scalar best = 1e30;
        labelList m(nBig, 0);
        for (label code = 0; code < 243; ++code)
        {
            label c = code;
            labelList hit(nSmall, 0);
            scalar s = 0;
            for (label k = 0; k < nBig; ++k)
            {
                m[k] = c % 3; c /= 3;
                ++hit[m[k]];
                s += split ? magSqr(b[k] - a[m[k]]) : magSqr(a[k] - b[m[k]]);
            }
            if (hit[0] && hit[1] && hit[2]) best = std::min(best, s);
        }
        EXPECT_NEAR(cost, best, 1e-12) << (split ? "split" : "merge");
    }
}


TEST(pathLineControl, arcLengthSpeedAndTangent)
{
    // Straight path along x, 1 m at 0.5 m/s from t = 0.2
    autoPtr<controlModel> c = controlModel::New
    (
        dict("control { type pathLine; points ((0 0 0) (0.4 0 0) (1 0 0));"
             " speed 0.5; startTime 0.2; h 0.1; }"),
        fileName()
    );
    sphFluidState s;
    s.setSize(3);
    s.x[0] = point(0.01, 0, 0); s.x[1] = point(0.5, 0, 0); s.x[2] = point(-0.3, 0, 0);
    s.h = 0.05;
    c->initialise(s, 0, pointField());
    ASSERT_EQ(c->positions().size(), 1);
    EXPECT_EQ(c->origins()[0], s.x[0]);          // nearest to the start
    EXPECT_EQ(c->lengths()[0], 0.1);
    c->move(0.1);                                 // before the start: resting
    EXPECT_EQ(c->positions()[0], s.x[0]);
    EXPECT_EQ(mag(c->velocities()[0]), 0);
    c->move(1.2);                                 // 0.5 m along
    EXPECT_NEAR(c->positions()[0].x(), 0.51, 1e-12);
    EXPECT_NEAR(c->velocities()[0].x(), 0.5, 1e-12);
    c->move(5);                                   // past the end: stopped there
    EXPECT_NEAR(c->positions()[0].x(), 1.01, 1e-12);
    EXPECT_EQ(mag(c->velocities()[0]), 0);
}


TEST(pathLineControl, badInput)
{
    auto err = [](const std::string& d)
    {
        return ioErrorOf([&]{ controlModel::New(dict("control {" + d + "}"), fileName()); });
    };
    EXPECT_NE(err("type pathLine; points ((0 0 0) (1 0 0)); speed 0;").find("speed must be positive"),
              std::string::npos);
    EXPECT_NE(err("type pathLine; points ((0 0 0) (1 0 0)); times (0 1 2);").find("one arrival time per point"),
              std::string::npos);
    EXPECT_NE(err("type pathLine; points ((0 0 0) (1 0 0) (2 0 0)); times (0 2 1);").find("times must increase"),
              std::string::npos);
    EXPECT_NE(err("type pathLine; points ((0 0 0) (1 0 0)); speed 1; interpretation push;").find("push"),
              std::string::npos);
    EXPECT_NE(err("type steer;").find("Unknown control type steer"), std::string::npos);
    const std::string line = "type pathLine; points ((0 0 0) (1 0 0)); speed 1; ";
    const std::string badLength = err(line + "length adaptive;");
    EXPECT_NE(badLength.find("adaptive"), std::string::npos) << badLength;
    EXPECT_NE(badLength.find("contourDensity"), std::string::npos) << badLength;
    EXPECT_NE(err(line + "epsilon 2;").find("epsilon"), std::string::npos);
    EXPECT_NE(err(line + "stretch 0.5;").find("stretch must be >= 1"), std::string::npos);
    EXPECT_NE(err("type keyFrame; target { type reebGraph; levels 4; frames ({ time 0; surface missing.stl; }"
                  " { time 1; surface missing.stl; }); }").find("missing.stl"), std::string::npos);
    EXPECT_NE(err("type keyFrame; target { type reebGraph; levels 4; frames ({ time 1; surface a.stl; }"
                  " { time 0; surface a.stl; }); }").find("increase"), std::string::npos);
}


// The shape term on a unit sphere (both frames the same target): a particle
// 0.2 outside (beyond falloff 0.05) is pulled straight at the centre with
// the full attraction, one 0.025 outside with half (the falloff's ramp),
// one inside not at all; a path has no target for it, a negative falloff
// is refused
TEST(keyFrameControl, shapeTermPullsStrayFluidIn)
{
    char tmpl[] = "/tmp/controlTests.XXXXXX";
    const fileName dir(mkdtemp(tmpl));
    targetShape::New(dict("type sphere; centre (0 0 0); radius 1;"))->writeSTL(0.05, dir/"ball.stl");
    const std::string target =
        "target { type reebGraph; levels 4; frames ({ time 0; surface ball.stl; }"
        " { time 1; surface ball.stl; }); } ";
    const autoPtr<controlModel> c = controlModel::New
    (
        dict("control { type keyFrame; " + target + "shape { attraction 10; falloff 0.05; } }"), dir
    );
    sphFluidState s;
    s.nDim = 3;
    s.setSize(3);
    s.a = Zero;
    forAll(s.id, i) s.id[i] = i;
    const vector dir1 = vector(1, 2, 2)/3;
    s.x[0] = 1.2*dir1;
    s.x[1] = 1.025*dir1;
    s.x[2] = 0.5*dir1;
    c->addShapeAccelerations(s, 0.5);
    // The mesh's facets sit up to ~1e-3 inside the sphere: tolerances 2 %
    EXPECT_NEAR(mag(s.a[0]), 10, 0.2);
    EXPECT_GT(-(s.a[0] & dir1), 0.999*mag(s.a[0]));
    EXPECT_NEAR(mag(s.a[1]), 5, 0.2);
    EXPECT_GT(-(s.a[1] & dir1), 0.99*mag(s.a[1]));
    EXPECT_EQ(mag(s.a[2]), 0);

    // Later steps: a small move is extrapolated along the stored gradient
    // (1.025 -> 1.03: 6), a large one recomputed (inside -> 1.1 out: 10)
    s.a = Zero;
    s.x[1] = 1.03*dir1;
    s.x[2] = 1.1*dir1;
    c->addShapeAccelerations(s, 0.5);
    EXPECT_NEAR(mag(s.a[1]), 6, 0.2);
    EXPECT_NEAR(mag(s.a[2]), 10, 0.2);
    EXPECT_GT(-(s.a[2] & dir1), 0.999*mag(s.a[2]));

    // Between two different frames (radius 1 at t = 0, 2 at t = 1) the
    // signed distances blend with the frame weight, and follow it without
    // the particles moving: at r = 1.45, w 0.5 gives phi -0.05 (inside, no
    // pull), w 0.25 gives 0.2 (outside: the full pull); r = 1.52 at w 0.5
    // gives 0.02 (the ramp: 4)
    targetShape::New(dict("type sphere; centre (0 0 0); radius 2;"))->writeSTL(0.05, dir/"big.stl");
    const autoPtr<controlModel> grow = controlModel::New
    (
        dict
        (
            "control { type keyFrame; target { type reebGraph; levels 4; frames"
            " ({ time 0; surface ball.stl; } { time 1; surface big.stl; }); }"
            " shape { attraction 10; falloff 0.05; } }"
        ),
        dir
    );
    s.setSize(2);
    s.a = Zero;
    s.id[0] = 0;
    s.id[1] = 1;
    s.x[0] = 1.45*dir1;
    s.x[1] = 1.52*dir1;
    grow->addShapeAccelerations(s, 0.5);
    EXPECT_EQ(mag(s.a[0]), 0);
    EXPECT_NEAR(mag(s.a[1]), 4, 0.2);
    s.a = Zero;
    grow->addShapeAccelerations(s, 0.25);
    EXPECT_NEAR(mag(s.a[0]), 10, 0.2);
    EXPECT_GT(-(s.a[0] & dir1), 0.999*mag(s.a[0]));

    auto err = [&](const std::string& d)
    {
        return ioErrorOf([&]{ controlModel::New(dict("control {" + d + "}"), dir); });
    };
    EXPECT_NE(err("type keyFrame; " + target + "shape { attraction 10; falloff -1; }").find("falloff -1"),
              std::string::npos);
    EXPECT_NE(err("type pathLine; points ((0 0 0) (1 0 0)); speed 1; shape { attraction 10; falloff 0.05; }")
              .find("a pathLine has no target"), std::string::npos);
    EXPECT_NE(err("type pathLine; points ((0 0 0) (1 0 0)); speed 1; edgeSpacing 0.5;")
              .find("edgeSpacing: a keyFrame option"), std::string::npos);
    rmDir(dir);
}


// Covering control particles (`edgeSpacing`): on a rod (a capsule of
// radius 0.2 and length 2 along z) and on a unit sphere, each cut into 4
// slabs, the nodes' contour-fitted kernels leave the target between the
// slabs and beyond the end nodes bare; particles along the edges every
// half kernel radius, and towards the tips, cover it. Coverage is the
// fraction of uniformly random points of the solid within some control
// particle's support kappa h_c (a Monte Carlo count against the STL's
// inside test). The rod's nodes alone cover under 0.6 of it; with the
// edges, more particles, and both targets over 0.95 (the sphere's wide
// slabs are covered by their nodes already). A negative spacing is
// refused.
TEST(keyFrameControl, edgeParticlesCoverTheVolume)
{
    char tmpl[] = "/tmp/controlTests.XXXXXX";
    const fileName dir(mkdtemp(tmpl));
    targetShape::New(dict("type capsule; p1 (0 0 -1); p2 (0 0 1); radius 0.2;"))
        ->writeSTL(0.04, dir/"rod.stl");
    targetShape::New(dict("type sphere; centre (0 0 0); radius 1;"))->writeSTL(0.05, dir/"ball.stl");

    // A fluid to start from
    const sphFluidState s = blockFluid(3, vector(0.1, 0.1, 0.5), 0.05);
    auto coverage = [&](const word& target, const std::string& extra, label& nControl)
    {
        const targetSurface surface(dir/target + ".stl", dictionary(), "surface");
        const boundBox bb(surface.bounds());
        std::mt19937 gen(11);
        std::uniform_real_distribution<double> u(0, 1);
        pointField samples;
        while (samples.size() < 4000)
        {
            const point p = bb.min() + cmptMultiply(vector(u(gen), u(gen), u(gen)), bb.span());
            if (surface.inside(p)) samples.append(p);
        }
        autoPtr<controlModel> c = controlModel::New
        (
            dict
            (
                "control { type keyFrame; length contour; " + extra + " target { type reebGraph;"
                " levels 4; direction (0 0 1); frames ({ time 0; surface ball.stl; }"
                " { time 1; surface " + target + ".stl; }); } }"
            ),
            dir
        );
        c->initialise(s, 0, pointField());
        c->move(1);
        nControl = c->positions().size();
        return coveredFraction(samples, c());
    };
    for (const word target : {"rod", "ball"})
    {
        label nNodes = 0, nCover = 0;
        const scalar nodesOnly = coverage(target, "", nNodes);
        const scalar withEdges = coverage(target, "edgeSpacing 0.5;", nCover);
        Info<< target << " coverage: nodes " << nodesOnly << " (" << nNodes
            << " particles), with edges " << withEdges << " (" << nCover << ")" << endl;
        EXPECT_GT(nCover, nNodes);
        // The sphere's wide slabs are covered by their nodes already
        if (target == "rod")
        {
            EXPECT_LT(nodesOnly, 0.6);
        }
        EXPECT_GE(withEdges, nodesOnly) << target;
        EXPECT_GT(withEdges, 0.95) << target;
    }
    label n;
    EXPECT_NE(ioErrorOf([&]{ coverage("rod", "edgeSpacing -1;", n); }).find("edgeSpacing -1"),
              std::string::npos);
    rmDir(dir);
}


// Volume parcels (`parcels n`): a unit ball cut into 60 parcels of about
// equal volume (the largest under 1.6 times the smallest; their volumes,
// 4/3 pi h^3 each, sum to the ball's within 3 %), whose supports cover it
// (99 % of random points); and between two frames of the same ball, the
// second moved by (3 0 0), the one-to-one matching is that translation:
// the control particles move at (3 0 0) m/s to 5 % on average (the two
// meshes differ, so the parcels do a little). Negative counts, or parcels
// with edgeSpacing, are refused.
TEST(keyFrameControl, parcelsCoverTheVolumeAndTransportIt)
{
    char tmpl[] = "/tmp/controlTests.XXXXXX";
    const fileName dir(mkdtemp(tmpl));
    targetShape::New(dict("type sphere; centre (0 0 0); radius 1;"))->writeSTL(0.05, dir/"ball.stl");
    targetShape::New(dict("type sphere; centre (3 0 0); radius 1;"))->writeSTL(0.05, dir/"moved.stl");
    // 64 fluid particles: a parcel holds at least one
    const sphFluidState s = blockFluid(4, vector(0.5, 0.5, 0.5), 0.1);
    const std::string frames =
        " target { type reebGraph; levels 4; frames ({ time 0; surface ball.stl; }"
        " { time 1; surface ball.stl; } { time 2; surface moved.stl; }); } ";
    autoPtr<controlModel> c = controlModel::New(dict("control { type keyFrame; parcels 60;" + frames + "}"), dir);
    c->initialise(s, 0, pointField());

    // Between the second and third frames: the translation
    c->move(1.5);
    ASSERT_EQ(c->positions().size(), 60);
    scalar meanErr = 0;
    for (const vector& U : c->velocities()) meanErr += mag(U - vector(3, 0, 0))/60;
    EXPECT_LT(meanErr, 0.15);

    // At the last frame: the parcels of the moved ball
    c->move(2);
    const scalarField& h = c->lengths();
    scalar vSum = 0;
    for (const scalar r : h) vSum += 4.0/3*constant::mathematical::pi*pow3(r);
    EXPECT_NEAR(vSum, 4.0/3*constant::mathematical::pi, 0.03*4.0/3*constant::mathematical::pi);
    EXPECT_LT(pow3(max(h)/min(h)), 1.6);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    pointField samples;
    while (samples.size() < 3000)
    {
        const vector r(u(gen), u(gen), u(gen));
        if (mag(r) < 1) samples.append(point(3, 0, 0) + r);
    }
    const scalar covered = coveredFraction(samples, c());
    Info<< "parcels: mean velocity error " << meanErr << " m/s, volume " << vSum
        << ", largest/smallest " << pow3(max(h)/min(h)) << ", coverage "
        << covered << endl;
    EXPECT_GT(covered, 0.99);

    EXPECT_NE(ioErrorOf([&]{ controlModel::New(dict("control { type keyFrame; parcels -1;" + frames + "}"), dir); })
              .find("parcels -1"), std::string::npos);
    EXPECT_NE(ioErrorOf([&]{ controlModel::New(dict("control { type keyFrame; parcels 10; edgeSpacing 0.5;" + frames + "}"), dir); })
              .find("cannot go with it"), std::string::npos);
    rmDir(dir);
}


TEST(controlModel, velocityConstraintKeepsTheLastKickOnRequest)
{
    // One control particle resting at the origin of a straight path
    // (startTime 10: it has not set off), three fluid particles at 0,
    // 0.5 h_c and 1.5 h_c from it; strength 2 holds the first fully
    const scalar hc = 0.1, lastKick = 5e-4;
    IStringStream ks("type wendlandC2;");
    const autoPtr<sphKernel> kernel(sphKernel::New(dictionary(ks), 3));
    const sphKernelTable W(*kernel);
    for (const bool keep : {false, true})
    {
        autoPtr<controlModel> c = controlModel::New
        (
            dict
            (
                std::string("control { type pathLine; points ((0 0 0) (1 0 0));"
                " speed 0.5; startTime 10; h 0.1; length fixed;"
                " interpretation velocity; strength 2; keepForces ")
              + (keep ? "yes" : "no") + "; }"
            ),
            fileName()
        );
        sphFluidState s;
        s.setSize(3);
        const scalar r0[3] = {0, 0.5*hc, 1.5*hc};
        forAll(s.x, i)
        {
            s.x[i] = point(r0[i], 0, 0);
            s.h[i] = 0.05;
            s.id[i] = i;
            s.U[i] = vector(0.2, -0.1*i, 0.3);
            s.a[i] = vector(0, 100, -50*i);
        }
        c->initialise(s, 0, pointField());
        c->move(0);
        ASSERT_EQ(mag(c->velocities()[0]), 0);
        cellGrid grid;
        boundBox box(s.x);
        box.inflate(1);
        grid.reset(box, sphKernel::kappa*hc, Vector<label>(1, 1, 1));
        s.permute(grid.sort(s.x));
        s.listKappa = sphKernel::kappa;
        const vectorField U0(s.U), a(s.a);
        const vector g(0, 0, -9.81);
        c->constrainVelocities(s, W, grid, lastKick, g);
        forAll(s.x, i)
        {
            // The blend written out: s_i = min(1, 2 W(r)/W(0)), towards
            // the resting control's 0 plus the kept kick of all but gravity
            const scalar r = mag(s.x[i] - c->positions()[0]);
            const scalar si = min(scalar(1), 2*kernel->W(r, hc)/kernel->W(0, hc));
            const vector target = (keep ? lastKick : 0)*(a[i] - g);
            const vector expected = U0[i] + si*(target - U0[i]);
            EXPECT_LT(mag(s.U[i] - expected), 1e-9)
                << "particle at r = " << r << " keepForces " << keep;
        }
    }
}
