/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    isph's pressure Poisson matrix (pressurePoisson) on a 2D lattice whose
    outer band (beyond the kernel's reach of the inside) is Dirichlet:
    a linear pressure on the band with no source is reproduced inside to
    the solver's tolerance (a linear field is harmonic for the Morris
    Laplacian on a symmetric lattice), by BiCGSTAB and CG; a quadratic
    one, p = x^2 + y^2 with the source -div(grad p/rho) = -4/rho, within
    3 % of its range (the Laplacian of a quadratic on the lattice at h =
    1.3 dx is the moment matrix's 0.974 of the exact one).
    bonetLok's correction: the corrected SPH gradient of a linear field,
    sum_j V_j (f_j - f_i) L_i grad W_ij, is the exact gradient wherever the
    moment matrix needs no guard (edges included), where the plain one is
    2.6 % short inside; a near-singular moment matrix's inverse is bounded
    by 1/minEigenvalue.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "pressurePoisson.H"
#include "bonetLok.H"
#include "sphKernel.H"
#include "IStringStream.H"
#include "testLattice.H"

using namespace Foam;

namespace
{

const scalar dx = 0.01, h = 1.3*dx, rho0 = 1000;
const label side = 24;

struct latticeCase
{
    autoPtr<sphKernel> kernel;
    autoPtr<sphKernelTable> W;
    sphFluidState s;

    latticeCase()
    {
        IStringStream is("type wendlandC2;");
        kernel = sphKernel::New(dictionary(is), 2);
        W.reset(new sphKernelTable(*kernel));
        s = squareLattice(side, dx, rho0*dx*dx, h, *W);
        s.rho = rho0;
        s.emptyDir = 2;
    }

    //- Within the kernel's reach of the lattice's edge
    bool band(const label i) const
    {
        const scalar reach = sphKernel::kappa*h + 1e-9;
        const scalar L = (side - 1)*dx;
        const point& x = s.x[i];
        return x.x() < reach || x.y() < reach || x.x() > L - reach || x.y() > L - reach;
    }
};


//- The largest error inside against exact(x), and the rows solved
scalar solveAgainst
(
    latticeCase& c,
    const pressurePoisson::solverType solver,
    const std::function<scalar(const point&)>& exact,
    const scalar source,
    label& rows
)
{
    const sphFluidState& s = c.s;
    boolList dirichlet(s.size());
    scalarField p(s.size(), Zero);
    forAll(p, i)
    {
        dirichlet[i] = c.band(i);
        if (dirichlet[i]) p[i] = exact(s.x[i]);
    }
    pressurePoisson poisson(solver, pressurePoisson::preconditionerType::diagonal, 1e-10, 2000);
    poisson.assemble(s, *c.W, nullptr, Zero, dirichlet, scalarField(s.size(), source), p);
    scalar residual = 0;
    poisson.solve(p, residual);
    rows = poisson.nRows();
    scalar worst = 0;
    forAll(p, i)
    {
        if (!dirichlet[i]) worst = max(worst, mag(p[i] - exact(s.x[i])));
    }
    return worst;
}

} // End anonymous namespace


TEST(pressurePoisson, linearPressureIsReproduced)
{
    latticeCase c;
    auto linear = [](const point& x) { return 100 + 3000*x.x() - 2000*x.y(); };
    for (const auto solver : {pressurePoisson::solverType::BiCGSTAB, pressurePoisson::solverType::CG})
    {
        label rows = 0;
        const scalar worst = solveAgainst(c, solver, linear, 0, rows);
        EXPECT_GT(rows, 250) << "too few inner particles";
        EXPECT_LT(worst, 1e-6*100) << pressurePoisson::solverNames[solver];
    }
}


TEST(pressurePoisson, quadraticPressureSolvesPoisson)
{
    latticeCase c;
    const point centre(0.5*(side - 1)*dx, 0.5*(side - 1)*dx, 0);
    auto quadratic = [&](const point& x) { return 1e4*magSqr(x - centre); };
    // -div(grad p/rho) = -4e4/rho
    label rows = 0;
    const scalar worst =
        solveAgainst(c, pressurePoisson::solverType::BiCGSTAB, quadratic, -4e4/rho0, rows);
    const scalar range = quadratic(point(0, 0, 0));
    std::cout << "    quadratic pressure: largest error inside " << worst/range
              << " of its range" << std::endl;
    EXPECT_LT(worst, 0.03*range);
    // A solve that ignored the source (p harmonic) is far off
    const scalar harmonic =
        solveAgainst(c, pressurePoisson::solverType::BiCGSTAB, quadratic, 0, rows);
    EXPECT_GT(harmonic, 0.1*range);
}


TEST(bonetLok, correctedGradientOfALinearFieldIsExact)
{
    latticeCase c;
    sphFluidState& s = c.s;
    IStringStream is("type bonetLok;");
    const dictionary dict(is);
    gradientCorrectionModels::bonetLok model(dict);
    model.correct(s, *c.W, false, rho0);

    symmTensorField M;
    gradientCorrectionModels::bonetLok::momentMatrix(s, *c.W, false, rho0, M);
    const vector gradF(3, -2, 0);
    auto f = [&](const point& x) { return 5 + (gradF & x); };
    label checked = 0, edges = 0;
    scalar worst = 0, plainInside = 0;
    forAll(s.x, i)
    {
        // Only where no eigenvalue was held (2D: xx, xy, yy)
        const scalar tr = M[i].xx() + M[i].yy();
        const scalar det = M[i].xx()*M[i].yy() - sqr(M[i].xy());
        const scalar lMin = 0.5*tr - Foam::sqrt(max(0.25*sqr(tr) - det, scalar(0)));
        if (lMin < 0.5 + 1e-6) continue;
        vector g(Zero), plain(Zero);
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const vector gW = s.gradW[k]*(s.x[i] - s.x[j]);
            const scalar df = s.m[j]/s.rho[j]*(f(s.x[j]) - f(s.x[i]));
            g += df*(s.L[i] & gW);
            plain += df*gW;
        }
        worst = max(worst, mag(g - gradF)/mag(gradF));
        if (!c.band(i)) plainInside = max(plainInside, mag(plain - gradF)/mag(gradF));
        if (c.band(i)) ++edges;
        ++checked;
    }
    std::cout << "    bonetLok: " << checked << " particles checked (" << edges
              << " near the edge), corrected gradient error " << worst
              << ", plain gradient inside " << plainInside << std::endl;
    EXPECT_GT(edges, 100);
    // computeDirect (closed-form 3x3 eigensolver) is good to about 1e-10
    EXPECT_LT(worst, 1e-8);
    EXPECT_GT(plainInside, 0.02) << "the lattice's plain gradient should be short";
}


TEST(bonetLok, nearSingularMomentMatrixIsGuarded)
{
    // One neighbour along x: M has rank 1
    const symmTensor M(0.3, 0, 0, 1e-12, 0, 0);
    const scalar minEigenvalue = 0.5;
    const symmTensor L = gradientCorrectionModels::bonetLok::guardedInverse(M, minEigenvalue, 2);
    EXPECT_NEAR(L.xx(), 1/minEigenvalue, 1e-12);
    EXPECT_NEAR(L.yy(), 1/minEigenvalue, 1e-12);
    EXPECT_NEAR(L.zz(), 1, 1e-12) << "2D: the empty direction is left alone";
    // A well-conditioned one is inverted as it is
    const symmTensor N(0.9, 0.1, 0, 0.8, 0, 1);
    const symmTensor LN = gradientCorrectionModels::bonetLok::guardedInverse(N, minEigenvalue, 2);
    const tensor I = tensor(N) & tensor(LN);
    EXPECT_NEAR(I.xx(), 1, 1e-12);
    EXPECT_NEAR(I.xy(), 0, 1e-12);
    EXPECT_NEAR(I.yy(), 1, 1e-12);
}
