/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Skeleton library tests on shapes whose Reeb graph is known, meshed by
    the tests themselves (targetShape, CGAL's implicit mesher): node, edge,
    loop and type counts; node positions against analytic slab centroids
    as the mesh is refined; contour lengths against circumferences; the
    simplified levelCentroids merging branches; path sampling; key frames;
    bad input.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "skeletonModel.H"
#include "testDictionary.H"
#include "skeletonSequence.H"
#include "skeletonVtkWriter.H"
#include "targetShape.H"
#include "targetSurface.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "IStringStream.H"
#include "contour.H"
#include "sphKernel.H"

#include <functional>
#include <map>
#include <unistd.h>

using namespace Foam;
using sphUnitTests::dict;
using sphUnitTests::ioErrorOf;
using constant::mathematical::pi;

namespace
{

//- Shapes written once into a temporary triSurface folder
class skeletonShapes : public ::testing::Test
{
protected:

    static fileName dir_;

    static void SetUpTestSuite()
    {
        char tmpl[] = "/tmp/skeletonTests.XXXXXX";
        dir_ = fileName(mkdtemp(tmpl));
        const std::map<std::string, std::string> shapes =
        {
            {"sphere", "type sphere; centre (0 0 0); radius 1;"},
            {"capsule", "type capsule; p1 (0 0 -1); p2 (0 0 1); radius 0.5;"},
            {"torusRim", "type torus; centre (0 0 0); axis (0 1 0); R 1; r 0.3;"},
            {"torusFlat", "type torus; centre (0 0 0); axis (0 0 1); R 1; r 0.3;"},
            {"yShape", "type union; shapes ("
                "{ type capsule; p1 (0 0 -1.2); p2 (0 0 0); radius 0.3; }"
                "{ type capsule; p1 (0 0 0); p2 (0.8 0 1); radius 0.3; }"
                "{ type capsule; p1 (0 0 0); p2 (-0.8 0 1); radius 0.3; });"},
            {"twoSpheres", "type union; shapes ("
                "{ type sphere; centre (-1.5 0 0); radius 1; }"
                "{ type sphere; centre (1.5 0 0); radius 1; });"},
            {"genus2", "type union; shapes ("
                "{ type torus; centre (-0.9 0 0); axis (0 1 0); R 1; r 0.3; }"
                "{ type torus; centre (0.9 0 0); axis (0 1 0); R 1; r 0.3; });"},
        };
        for (const auto& s : shapes)
        {
            targetShape::New(dict(s.second))->writeSTL(0.08, dir_/(s.first + ".stl"));
        }
        for (const scalar size : {0.2, 0.1, 0.05})
        {
            targetShape::New(dict(shapes.at("sphere")))
                ->writeSTL(size, dir_/("sphere" + Foam::name(size) + ".stl"));
        }
    }

    static void TearDownTestSuite() { rmDir(dir_); }

    static skeleton extract(const std::string& text)
    {
        return skeletonModel::New(dict(text), dir_)->extract();
    }

    static skeleton reeb(const std::string& surface, const label K = 16)
    {
        return extract
        (
            "type reebGraph; surface " + surface + ".stl; levels "
          + std::to_string(K) + ";"
        );
    }
};

fileName skeletonShapes::dir_;

} // End anonymous namespace


// Known Reeb graphs: counts of nodes, edges, loops, pieces and node types
TEST_F(skeletonShapes, sphereIsAChainWithTwoEnds)
{
    const skeleton s = reeb("sphere");
    EXPECT_EQ(s.size(), 16);
    EXPECT_EQ(s.edges().size(), 15);
    EXPECT_EQ(s.nLoops(), 0);
    EXPECT_EQ(s.nComponents(), 1);
    EXPECT_EQ(s.count(skeleton::nodeType::end), 2);
    EXPECT_EQ(s.count(skeleton::nodeType::regular), 14);
}

TEST_F(skeletonShapes, capsuleIsAChainWithTwoEnds)
{
    const skeleton s = reeb("capsule", 24);
    EXPECT_EQ(s.size(), 24);
    EXPECT_EQ(s.nLoops(), 0);
    EXPECT_EQ(s.count(skeleton::nodeType::end), 2);
}

TEST_F(skeletonShapes, torusOnItsRimHasOneLoop)
{
    const skeleton s = reeb("torusRim");
    EXPECT_EQ(s.nLoops(), 1);
    EXPECT_EQ(s.nComponents(), 1);
    EXPECT_EQ(s.count(skeleton::nodeType::split), 1);
    EXPECT_EQ(s.count(skeleton::nodeType::merge), 1);
    EXPECT_EQ(s.count(skeleton::nodeType::end), 2);
}

// nodePlacement inside: on shapes with holes and branches, slab pieces
// that wrap round a hole or span two legs have centroids in empty space;
// moved, every node is strictly inside the solid, the graph unchanged, and
// nodes already inside are not moved
TEST_F(skeletonShapes, insidePlacementPutsEveryNodeInTheSolid)
{
    for
    (
        const std::string shape :
        {"torusRim", "torusRim (1 0 0)", "torusFlat", "genus2", "genus2 (1 0 0)", "genus2 (1 0 1)", "yShape"}
    )
    {
        const std::string::size_type sp = shape.find(' ');
        const std::string base =
            "type reebGraph; surface " + shape.substr(0, sp) + ".stl; levels 16;"
          + (sp == std::string::npos ? "" : " direction " + shape.substr(sp + 1) + ";");
        const skeleton c = extract(base);
        const skeleton s = extract(base + " nodePlacement inside;");
        ASSERT_EQ(s.size(), c.size()) << shape;
        EXPECT_EQ(s.edges().size(), c.edges().size()) << shape;
        label outside = 0, moved = 0;
        forAll(s.nodes(), i)
        {
            const point& p = s.nodes()[i].position;
            const point& pc = c.nodes()[i].position;
            outside += !c.surface()->inside(pc);
            EXPECT_TRUE(s.surface()->inside(p)) << shape << " node " << i << " at " << p.x() << " " << p.y() << " " << p.z();
            if (c.surface()->inside(pc) && c.surface()->signedDistance(pc) < -0.05)
            {
                EXPECT_TRUE(p == pc) << shape << " node " << i << " was inside but moved";
            }
            moved += p != pc;
            // Still on its own slab
            EXPECT_NEAR(s.nodes()[i].height, c.nodes()[i].height, 1.0/16*4) << shape;
        }
        Info<< "    " << shape.c_str() << ": " << outside << " of " << c.size()
            << " centroids outside the solid, " << moved << " nodes moved" << endl;
        if (shape == "torusFlat")
        {
            EXPECT_EQ(outside, c.size());
        }
    }
}


TEST_F(skeletonShapes, flatTorusHasNoLoopAtTheLevels)
{
    // Every slab is one annulus: its outer and inner walls are one solid
    const skeleton s = reeb("torusFlat", 8);
    EXPECT_EQ(s.size(), 8);
    EXPECT_EQ(s.nLoops(), 0);
    EXPECT_EQ(s.count(skeleton::nodeType::end), 2);
}

TEST_F(skeletonShapes, yShapeHasOneBranchAndThreeEnds)
{
    const skeleton s = reeb("yShape");
    EXPECT_EQ(s.nLoops(), 0);
    EXPECT_EQ(s.count(skeleton::nodeType::split), 1);
    EXPECT_EQ(s.count(skeleton::nodeType::merge), 0);
    EXPECT_EQ(s.count(skeleton::nodeType::end), 3);
}

TEST_F(skeletonShapes, twoSpheresAreTwoComponents)
{
    const skeleton s = reeb("twoSpheres");
    EXPECT_EQ(s.nComponents(), 2);
    EXPECT_EQ(s.size(), 32);
    EXPECT_EQ(s.nLoops(), 0);
    EXPECT_EQ(s.count(skeleton::nodeType::end), 4);
}

TEST_F(skeletonShapes, genus2HasTwoLoops)
{
    const skeleton s = reeb("genus2");
    EXPECT_EQ(s.nLoops(), 2);
    EXPECT_EQ(s.nComponents(), 1);
    EXPECT_EQ(s.count(skeleton::nodeType::split), 2);
    EXPECT_EQ(s.count(skeleton::nodeType::merge), 2);
}

TEST_F(skeletonShapes, meanCurvatureSeesTheTorusLoop)
{
    const skeleton s = extract("type meanCurvature; surface torusRim.stl;");
    EXPECT_GT(s.size(), 10);
    EXPECT_EQ(s.nLoops(), 1);
    EXPECT_EQ(s.nComponents(), 1);
    // Its nodes sit on the torus's core circle (radius 1 round the y axis)
    for (const skeleton::node& n : s.nodes())
    {
        EXPECT_NEAR(Foam::sqrt(sqr(n.position.x()) + sqr(n.position.z())), 1.0, 0.1);
    }
}


// The simplified model merges the two arms of the Y into one node between them
TEST_F(skeletonShapes, levelCentroidsMergesBranches)
{
    const skeleton lc = extract("type levelCentroids; surface yShape.stl; levels 16;");
    const skeleton rg = reeb("yShape");
    EXPECT_EQ(lc.size(), 16);
    EXPECT_EQ(lc.count(skeleton::nodeType::split), 0);
    EXPECT_EQ(lc.count(skeleton::nodeType::end), 2);

    // Top level: the full model has two arm nodes at |x| ~ 0.7, the
    // simplified one a single node near the axis, in neither arm
    label armNodes = 0;
    for (const skeleton::node& n : rg.nodes())
    {
        if (n.level == 15) { ++armNodes; EXPECT_GT(mag(n.position.x()), 0.5); }
    }
    EXPECT_EQ(armNodes, 2);
    const skeleton::node& top = lc.nodes().last();
    EXPECT_EQ(top.level, 15);
    EXPECT_LT(mag(top.position.x()), 0.05);
    EXPECT_FALSE(rg.inside(top.position));
}


// Centroids against the analytic slab centroid of a unit sphere, refined
TEST_F(skeletonShapes, sphereNodesConvergeToSlabCentroids)
{
    const label K = 8;
    scalar previous = VGREAT;
    for (const scalar size : {0.2, 0.1, 0.05})
    {
        const skeleton s = reeb("sphere" + Foam::name(size), K);
        const boundBox bb = s.surface()->bounds();
        const scalar zMin = bb.min().z(), dz = (bb.max().z() - zMin)/K;
        ASSERT_EQ(s.size(), K);
        scalar err = 0;
        for (const skeleton::node& n : s.nodes())
        {
            const scalar a = max(zMin + n.level*dz, -1.0);
            const scalar b = min(zMin + (n.level + 1)*dz, 1.0);
            const scalar V = pi*((b - a) - (pow3(b) - pow3(a))/3);
            const scalar Mz = pi*((sqr(b) - sqr(a))/2 - (pow4(b) - pow4(a))/4);
            err = max(err, mag(n.position - point(0, 0, Mz/V)));
            // Size: the radius of the slab's mean cross-section
            EXPECT_NEAR(n.size, Foam::sqrt(V/(pi*dz)), 0.03) << "size " << size;
        }
        Info<< "    sphere, edge " << size << ": max centroid error " << err << endl;
        EXPECT_LT(err, previous) << "no convergence at edge length " << size;
        previous = err;
    }
    // Measured 2.1e-4 at edge 0.05 (1.9e-3, 9.0e-4 coarser): 5e-4 leaves 2.3x
    EXPECT_LT(previous, 5e-4);
}


// Contours: a sphere's mid-slab circles, and a flat torus's two circles whose
// lengths add up to 4 pi R at every height
TEST_F(skeletonShapes, contourLengthsMatchCircumferences)
{
    const label K = 8;
    const skeleton s = reeb("sphere0.05", K);
    const boundBox bb = s.surface()->bounds();
    const scalar zMin = bb.min().z(), dz = (bb.max().z() - zMin)/K;
    for (const skeleton::node& n : s.nodes())
    {
        const scalar z = zMin + (n.level + 0.5)*dz;
        ASSERT_EQ(n.contours.size(), 1);
        const scalar L = 2*pi*Foam::sqrt(1 - sqr(z));
        EXPECT_NEAR(s.contourLength(&n - s.nodes().cdata()), L, 0.01*L);
    }

    const skeleton t = reeb("torusFlat", 6);
    for (label i = 0; i < t.size(); ++i)
    {
        EXPECT_EQ(t.nodes()[i].contours.size(), 2);
        EXPECT_NEAR(t.contourLength(i), 4*pi, 0.02*4*pi);
    }
}


// Queries: nearest node, distance to a contour along a direction, signed distance
TEST_F(skeletonShapes, queries)
{
    const skeleton s = reeb("sphere0.05", 8);
    const label mid = s.nearestNode(point(0.1, 0, 0.05));
    const skeleton::node& n = s.nodes()[mid];
    EXPECT_LT(mag(n.position - point(0, 0, 0.06)), 0.1);

    // From the node, any horizontal direction: the contour circle's radius
    const scalar r = Foam::sqrt(1 - sqr(n.position.z()));
    for (const vector& d : {vector(1, 0, 0), vector(0, -1, 0), vector(1, 1, 0.5)})
    {
        EXPECT_NEAR(s.contourDistance(mid, n.position, d), r, 0.01);
    }
    EXPECT_EQ(s.contourDistance(mid, n.position, vector(0, 0, 1)), VGREAT);

    EXPECT_NEAR(s.signedDistance(point::zero), -1, 0.01);
    EXPECT_NEAR(s.signedDistance(point(2, 0, 0)), 1, 0.01);
    EXPECT_TRUE(s.inside(point(0.5, 0.5, 0)));
    EXPECT_FALSE(s.inside(point(0.8, 0.8, 0)));
}


// Path-line: K arc-length samples with tangents
TEST_F(skeletonShapes, pathLineSamplesByArcLength)
{
    const skeleton L = extract("type pathLine; points ((0 0 0) (1 0 0) (1 2 0)); levels 4;");
    ASSERT_EQ(L.size(), 4);
    // Arc length 3: samples at 0, 1, 2, 3
    EXPECT_LT(mag(L.nodes()[1].position - point(1, 0, 0)), 1e-12);
    EXPECT_LT(mag(L.nodes()[2].position - point(1, 1, 0)), 1e-12);
    EXPECT_LT(mag(L.nodes()[3].position - point(1, 2, 0)), 1e-12);
    EXPECT_LT(mag(L.nodes()[2].tangent - vector(0, 1, 0)), 1e-12);
    EXPECT_EQ(L.count(skeleton::nodeType::end), 2);
    EXPECT_NEAR(L.signedDistance(point(0.5, 0.3, 0)), 0.3, 1e-12);
    EXPECT_FALSE(L.inside(point(0.5, 0, 0)));

    // A spline through points of a circle: equal steps along the circle
    std::string pts;
    for (label i = 0; i <= 8; ++i)
    {
        const scalar a = 0.5*pi*i/8;
        pts += "(" + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0)";
    }
    const skeleton S = extract("type pathLine; spline true; levels 5; points (" + pts + ");");
    for (label k = 0; k < 5; ++k)
    {
        const scalar a = 0.5*pi*k/4;
        EXPECT_LT(mag(S.nodes()[k].position - point(std::cos(a), std::sin(a), 0)), 2e-3);
        // Inside the path only: the spline's end conditions bend its end
        // tangents away from the circle's
        if (k > 0 && k < 4)
        {
            EXPECT_LT(mag(S.nodes()[k].tangent - vector(-std::sin(a), std::cos(a), 0)), 0.02);
        }
    }
}


// Key frames: one skeleton per frame, intervals between their times
TEST_F(skeletonShapes, keyFrameSequence)
{
    const skeletonSequence seq
    (
        dict
        (
            "type reebGraph; levels 8; frames ("
            "{ time 0; surface sphere.stl; }"
            "{ time 2; surface torusRim.stl; levels 16; });"
        ),
        dir_
    );
    ASSERT_EQ(seq.size(), 2);
    EXPECT_EQ(seq.frame(0).size(), 8);
    EXPECT_EQ(seq.frame(1).nLoops(), 1);
    EXPECT_EQ(seq.interval(0.5).first(), 0);
    EXPECT_DOUBLE_EQ(seq.interval(0.5).second(), 0.25);
    EXPECT_EQ(seq.interval(3).first(), 1);
    EXPECT_EQ(seq.interval(-1).first(), 0);
}


// VTK: both files appear, with the node and loop counts in them
TEST_F(skeletonShapes, vtkFilesHoldTheGraph)
{
    const skeleton s = reeb("torusRim", 8);
    const List<fileName> files = skeletonVtkWriter::write(s, dir_/"vtk"/"torus");
    ASSERT_EQ(files.size(), 2);
    for (const fileName& f : files) EXPECT_TRUE(isFile(f)) << f;
    EXPECT_FALSE(isFile(files[0] + ".tmp"));
    std::ifstream is(files[0]);
    std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("POINTS " + std::to_string(s.size()) + " double"), std::string::npos);
    EXPECT_NE(text.find("LINES " + std::to_string(s.edges().size()) + " "), std::string::npos);
}


// Bad input: clear IOerrors naming what is wrong
TEST_F(skeletonShapes, badInputErrors)
{
    auto bad = [](const std::string& text, const std::vector<std::string>& words)
    {
        const std::string msg = ioErrorOf([&]() { extract(text); });
        for (const auto& w : words)
        {
            EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' not in:\n" << msg;
        }
    };
    bad("type reebGraph; surface missing.stl; levels 8;", {"missing.stl", "surface", "no such file"});
    bad("type reebGraph; surface sphere.stl; levels 0;", {"levels", "out of range [1, 10000]"});
    bad("type reebGraph; surface sphere.stl; levels 8; direction (0 0 0);", {"direction", "zero"});
    bad("type pathLine; points ((0 0 0));", {"points", "at least 2"});
    bad("type reebGraf; surface sphere.stl; levels 8;", {"reebGraf", "reebGraph", "pathLine"});

    // An open surface: one triangle
    {
        OFstream os(dir_/"open.stl");
        os  << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
            << "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    }
    bad("type reebGraph; surface open.stl; levels 8;", {"open.stl", "not closed"});

    // Non-manifold: two closed tetrahedra sharing one edge
    {
        OFstream os(dir_/"bowtie.off");
        os  << "OFF\n6 8 0\n0 0 0\n1 0 0\n0.5 1 0.3\n0.5 0.2 1\n"
            << "0.5 -1 0.3\n0.5 -0.2 -1\n"
            << "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"
            << "3 0 4 1\n3 0 1 5\n3 1 4 5\n3 0 5 4\n";
    }
    bad("type reebGraph; surface bowtie.off; levels 8;", {"bowtie.off", "manifold"});

    // Key frames out of order
    const std::string msg = ioErrorOf
    (
        [&]()
        {
            skeletonSequence
            (
                dict
                (
                    "type reebGraph; levels 8; frames ("
                    "{ time 1; surface sphere.stl; } { time 0.5; surface sphere.stl; });"
                ),
                dir_
            );
        }
    );
    EXPECT_NE(msg.find("increase"), std::string::npos) << msg;
}


// ************************************************************************* //


// The contour weight scales a kernel radius to the mean distance to the
// contour: on a sphere's mid-slab circle of radius r, w_c R = r for any R
TEST_F(skeletonShapes, contourWeightFitsTheCircle)
{
    const skeleton s = reeb("sphere0.05", 8);
    for (label i = 1; i < s.size() - 1; ++i)
    {
        const skeleton::node& n = s.nodes()[i];
        const scalar r = s.contourLength(i)/(2*pi);
        for (const scalar R : {0.1, 0.5, 2.0})
        {
            const scalar w = s.contourWeight(i, R);
            EXPECT_NEAR(w*R, r, 0.01*r) << "node " << i << " at z " << n.position.z();
            // Contour outside the kernel circle: grow; inside: shrink
            EXPECT_EQ(w > 1, R < r);
            // A 2D run in the x-z plane sees the two rays along x only
            EXPECT_NEAR(s.contourWeight(i, R, 16, vector(0, 1, 0))*R, r, 0.01*r);
        }
    }
    // A node without contours leaves the radius alone
    const skeleton path = extract("type pathLine; points ((0 0 0) (1 0 0));");
    EXPECT_EQ(path.contourWeight(0, 0.3), 1);
}


// The contour smoothing-length model on a sphere: the control particle at
// a node (the particle nearest to it) gets kernel radius kappa h = the
// contour radius there; a particle halfway out of its kernel gets the
// blend b w_c + 1 - b with b = W(r, h)/W(0, h); one out of reach keeps h.
// contourDensity adds w_d = (rho/mean)^(-epsilon) on top.
TEST_F(skeletonShapes, contourModelFitsKernelsToTheContour)
{
    const std::string d =
        "skeleton { type reebGraph; surface sphere0.05.stl; levels 8; }"
        " nodes all; hMin 0.01; hMax 2; surfaceDir \"" + dir_ + "\";";
    smoothingLengthModels::contour model(dict(d));
    const skeleton& sk = model.target();
    ASSERT_EQ(model.nodes().size(), 8);
    const label c = 3;
    const point xc = sk.nodes()[c].position;
    const scalar r = sk.contourLength(c)/(2*pi);

    const autoPtr<sphKernel> k = sphKernel::New(dict("type wendlandC2;"), 3);
    const sphKernelTable W(*k);
    const scalar h = 0.05;
    sphFluidState s;
    s.setSize(3);
    // Particle 0 on node c, 1 at half its kernel radius sideways (nearer to
    // c than to any other node's), 2 far outside the sphere
    s.x[0] = xc;
    s.x[1] = xc + vector(h, 0, 0);
    s.x[2] = point(5, 5, 5);
    s.h = h;
    s.m = 1;
    model.initialise(s);
    auto noDensity = [](const smoothingLengthModel::selector&, scalarField*)
    {
        ADD_FAILURE() << "contour needs no density";
        return tmp<scalarField>(new scalarField());
    };
    ASSERT_TRUE(model.correct(s, W, noDensity));
    EXPECT_NEAR(W.kappa*s.h[0], r, 0.01*r);
    const scalar wc = r/(W.kappa*h);
    const scalar b = W.W(h, h)/W.W(0, h);
    EXPECT_NEAR(s.h[1], h*(b*wc + 1 - b), 0.01*h*wc);
    EXPECT_EQ(s.h[2], h);
}


// The mesher orders its work by memory addresses; meshSurface gives it an
// arena of its own (meshArena.H), so one dictionary gives one surface
// whatever the heap holds: the same torus meshed twice, with the heap
// churned by differently sized blocks in between, point for point. (With
// the heap's addresses it meshed differently in each case folder.)
TEST(targetShape, sameDictionarySameSurface)
{
    const autoPtr<targetShape> torus
    (
        targetShape::New(dict("type torus; centre (0 0 0); axis (0 1 0); R 1; r 0.3;"))
    );
    pointField p1, p2;
    faceList f1, f2;
    torus->meshSurface(0.1, p1, f1);
    std::vector<std::vector<char>> churn;
    for (int k = 1; k < 200; ++k) churn.emplace_back(37*k % 1013 + 8);
    torus->meshSurface(0.1, p2, f2);
    ASSERT_EQ(p1.size(), p2.size());
    ASSERT_EQ(f1.size(), f2.size());
    label samePoints = 0, sameFaces = 0;
    forAll(p1, i) samePoints += p1[i] == p2[i];
    forAll(f1, i) sameFaces += f1[i] == f2[i];
    EXPECT_EQ(samePoints, p1.size());
    EXPECT_EQ(sameFaces, f1.size());
}
