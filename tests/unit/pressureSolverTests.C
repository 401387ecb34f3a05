/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    The implicit pressure solvers' diagonal (DFSPH's factor, IISPH's a_ii)
    on a 2D lattice with a free edge and unequal masses, against the
    diagonal of the linear map it stands for, built here from the SPH
    momentum and continuity equations themselves: a pressure p on particle
    i alone accelerates i and its neighbours (symmetric pressure gradient),
    and the predicted density of i changes by dt times the continuity sum
    of those velocity changes. alpha_i times that change per unit p_i over
    dt^2 must be -1 (to the kernel table's interpolation error).

    The solves' iteration (implicitSolver::projectedJacobi) on operators
    written here from the same equations by brute force over all pairs
    with the kernel's own gradient: a compressed lattice reaches the
    density tolerance, and a converging velocity field is made
    divergence-free to the divergence tolerance, each in the iterations
    measured (with a margin), with p >= 0 and the errors checked here,
    in both iteration forms (projected and monotone).
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "implicitSolver.H"
#include "cellGrid.H"
#include "sphKernel.H"
#include "IStringStream.H"
#include "testLattice.H"

using namespace Foam;

namespace
{

//- A side x side 2D lattice of spacing dx, masses rho0 D^2 (D >= dx
//  compresses it), densities summed here, at rest
sphFluidState lattice
(
    const label side, const scalar dx, const scalar D, const scalar h,
    const sphKernel& kernel, const sphKernelTable& W
)
{
    sphFluidState s = squareLattice(side, dx, 1000*D*D, h, W);
    forAll(s.x, i)
    {
        s.rho[i] = 0;
        forAll(s.x, j) s.rho[i] += s.m[j]*kernel.W(mag(s.x[i] - s.x[j]), h);
    }
    return s;
}


//- The brute-force operators: continuity Drho/Dt and v += dt a_p(dp)
struct bruteForce
{
    sphFluidState& s;
    const sphKernel& kernel;
    const scalar h, dt;

    bool near(label i, label j) const
    {
        return j != i && mag(s.x[i] - s.x[j]) < sphKernel::kappa*h;
    }

    void rate(scalarField& drhodt) const
    {
        drhodt.setSize(s.size());
        forAll(s.x, i)
        {
            drhodt[i] = 0;
            forAll(s.x, j)
            {
                if (!near(i, j)) continue;
                drhodt[i] += s.m[j]*((s.U[i] - s.U[j]) & kernel.gradW(s.x[i] - s.x[j], h));
            }
        }
    }

    void apply(const scalarField& dp) const
    {
        vectorField a(s.size(), Zero);
        forAll(s.x, i)
        {
            forAll(s.x, j)
            {
                if (!near(i, j)) continue;
                a[i] -= s.m[j]*(dp[i]/sqr(s.rho[i]) + dp[j]/sqr(s.rho[j]))
                   *kernel.gradW(s.x[i] - s.x[j], h);
            }
        }
        s.U += dt*a;
    }
};

} // End anonymous namespace


TEST(implicitSolverDiagonal, matchesTheMomentumAndContinuityEquations)
{
    const label side = 9;
    const scalar dx = 0.01, h = 1.3*dx, dt = 1e-3;
    IStringStream is("type wendlandC2;");
    const autoPtr<sphKernel> kernel(sphKernel::New(dictionary(is), 2));
    const sphKernelTable W(*kernel);

    sphFluidState s;
    s.nDim = 2;
    s.setSize(side*side);
    forAll(s.x, i)
    {
        s.x[i] = point((i % side)*dx, (i/side)*dx, 0);
        s.h[i] = h;
        // Unequal masses and densities: the diagonal's m_i m_j term and
        // its rho_i^2 must be the right ones
        s.m[i] = 0.1*(1 + 0.3*Foam::sin(scalar(i)));
        s.rho[i] = 1000*(1 + 0.01*Foam::cos(scalar(i)));
        s.id[i] = i;
    }

    buildLists(s, W, h);

    scalarField alpha;
    implicitSolver::diagonal(s, W, false, alpha);

    // The map, by brute force over all pairs with the kernel's own gradient
    const label n = s.size();
    auto gradW = [&](label i, label j) { return kernel->gradW(s.x[i] - s.x[j], h); };
    label checked = 0;
    scalar worst = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar p = 1;
        vectorField dv(n, Zero);
        for (label j = 0; j < n; ++j)
        {
            if (j == i || mag(s.x[i] - s.x[j]) >= sphKernel::kappa*h) continue;
            // a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) gradW_ij, p_j = 0
            dv[i] -= dt*s.m[j]*p/sqr(s.rho[i])*gradW(i, j);
            // a_j = -m_i (p_j/rho_j^2 + p_i/rho_i^2) gradW_ji
            dv[j] -= dt*s.m[i]*p/sqr(s.rho[i])*gradW(j, i);
        }
        // d rho_i = dt sum_j m_j (dv_i - dv_j) . gradW_ij
        scalar drho = 0;
        for (label j = 0; j < n; ++j)
        {
            if (j == i || mag(s.x[i] - s.x[j]) >= sphKernel::kappa*h) continue;
            drho += dt*s.m[j]*((dv[i] - dv[j]) & gradW(i, j));
        }
        const scalar ratio = alpha[i]*drho/(dt*dt*p);
        worst = max(worst, mag(ratio + 1));
        ++checked;
    }
    EXPECT_EQ(checked, side*side);
    EXPECT_LT(worst, 1e-5) << "alpha_i d rho_i/(dt^2 p_i) differs from -1 by " << worst;
}


//- A lattice of 14 x 14 compressed 4 %: the iterations the solve takes to
//  the density tolerance (its own mean and worst errors checked here)
static label compressedLattice(const scalar relaxation, const bool monotone)
{
    // 14 x 14 particles of 1.02 dx's mass on a dx lattice: 4 % compressed
    const label side = 14;
    const scalar dx = 0.01, h = 1.3*dx, dt = 1e-3, rho0 = 1000, tol = 5e-4;
    IStringStream is("type wendlandC2;");
    const autoPtr<sphKernel> kernel(sphKernel::New(dictionary(is), 2));
    const sphKernelTable W(*kernel);
    sphFluidState s = lattice(side, dx, 1.02*dx, h, *kernel, W);
    const bruteForce op{s, *kernel, h, dt};

    scalarField alpha;
    implicitSolver::diagonal(s, W, false, alpha);
    auto error = [&](label i, scalar drhodt) { return s.rho[i] + dt*drhodt - rho0; };
    auto meanCompression = [&]()
    {
        scalarField drhodt;
        op.rate(drhodt);
        scalar sum = 0, worst = 0;
        forAll(s.x, i)
        {
            const scalar e = error(i, drhodt[i]);
            sum += max(e, scalar(0));
            worst = max(worst, e);
        }
        return Pair<scalar>(sum/s.size()/rho0, worst/rho0);
    };
    const Pair<scalar> before = meanCompression();
    EXPECT_GT(before.first(), 20*tol) << "the lattice is not compressed";

    scalarField p(s.size(), Zero), dp, drhodt;
    scalar finalError = 0;
    const label it = implicitSolver::projectedJacobi
    (
        alpha, 1/(dt*dt), rho0, tol, 2, 100, relaxation, monotone,
        [&](scalarField& r) { op.rate(r); },
        [&](const scalarField& d) { op.apply(d); },
        error, p, dp, drhodt, finalError
    );
    const Pair<scalar> after = meanCompression();
    Info<< "compressed lattice (" << (monotone ? "monotone" : "projected")
        << "): mean compression " << before.first() << " -> "
        << after.first() << " (worst " << before.second() << " -> "
        << after.second() << ") in " << it << " iterations" << endl;
    EXPECT_LE(finalError, tol);
    EXPECT_LE(after.first(), tol);
    // The worst particle too: the mean must not hide a compressed corner
    EXPECT_LT(after.second(), 10*tol);
    EXPECT_GE(min(p), 0);
    return it;
}


//- A converging flow on a 14 x 14 lattice: the iterations the solve takes
//  to the divergence tolerance
static label convergingFlow(const scalar relaxation, const bool monotone)
{
    // A lattice at its own spacing, every particle moving toward the
    // centre at 0.5 m/s per 0.1 m: Drho/Dt > 0 everywhere
    const label side = 14;
    const scalar dx = 0.01, h = 1.3*dx, dt = 1e-3, rho0 = 1000, tol = 1e-3;
    IStringStream is("type wendlandC2;");
    const autoPtr<sphKernel> kernel(sphKernel::New(dictionary(is), 2));
    const sphKernelTable W(*kernel);
    sphFluidState s = lattice(side, dx, dx, h, *kernel, W);
    const point centre(0.5*(side - 1)*dx, 0.5*(side - 1)*dx, 0);
    forAll(s.x, i) s.U[i] = -5*(s.x[i] - centre);
    const bruteForce op{s, *kernel, h, dt};

    scalarField alpha;
    implicitSolver::diagonal(s, W, false, alpha);
    auto error = [&](label, scalar drhodt) { return dt*drhodt; };
    auto meanDivergence = [&]()
    {
        scalarField drhodt;
        op.rate(drhodt);
        scalar sum = 0;
        forAll(s.x, i) sum += max(dt*drhodt[i], scalar(0));
        return sum/s.size()/rho0;
    };
    const scalar before = meanDivergence();
    EXPECT_GT(before, 5*tol) << "the flow does not converge";

    scalarField p(s.size(), Zero), dp, drhodt;
    scalar finalError = 0;
    const label it = implicitSolver::projectedJacobi
    (
        alpha, 1/(dt*dt), rho0, tol, 1, 100, relaxation, monotone,
        [&](scalarField& r) { op.rate(r); },
        [&](const scalarField& d) { op.apply(d); },
        error, p, dp, drhodt, finalError
    );
    const scalar after = meanDivergence();
    Info<< "converging flow (" << (monotone ? "monotone" : "projected")
        << "): mean dt Drho/Dt/rho0 " << before << " -> " << after
        << " in " << it << " iterations" << endl;
    EXPECT_LE(finalError, tol);
    EXPECT_LE(after, tol);
    EXPECT_GE(min(p), 0);
    return it;
}

TEST(implicitSolverIteration, compressedLatticeReachesTheDensityTolerance)
{
    // Measured 25 iterations (mean 0.036 -> 4.3e-4, worst 0.051 -> 1.3e-3)
    EXPECT_LE(compressedLattice(0.5, false), 30);
}


TEST(implicitSolverIteration, monotoneIterationCompressedLattice)
{
    // Relaxation 1, p only growing: measured 10 iterations (worst 0.0039
    // after), the projected form's 25 out of reach
    EXPECT_LE(compressedLattice(1, true), 13);
}


TEST(implicitSolverIteration, convergingFlowIsMadeDivergenceFree)
{
    // Measured 11 iterations (0.0087 -> 9.3e-4)
    EXPECT_LE(convergingFlow(0.5, false), 15);
}


TEST(implicitSolverIteration, monotoneIterationConvergingFlow)
{
    // Measured 5 iterations (0.0087 -> 8.7e-4), against 11 projected
    EXPECT_LE(convergingFlow(1, true), 7);
}
