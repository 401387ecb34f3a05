/*---------------------------------------------------------------------------*\
    The implicit pressure solvers' diagonal (DFSPH's factor, IISPH's a_ii)
    on a 2D lattice with a free edge and unequal masses, against the
    diagonal of the linear map it stands for, built here from the SPH
    momentum and continuity equations themselves: a pressure p on particle
    i alone accelerates i and its neighbours (symmetric pressure gradient),
    and the predicted density of i changes by dt times the continuity sum
    of those velocity changes. alpha_i times that change per unit p_i over
    dt^2 must be -1 (to the kernel table's interpolation error).
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "implicitSolver.H"
#include "cellGrid.H"
#include "sphKernel.H"
#include "IStringStream.H"

using namespace Foam;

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

    // Lists and pair gradients as the cloud keeps them: (dW/dr)/r per pair
    cellGrid grid;
    boundBox box(s.x);
    box.inflate(0.1);
    grid.reset(box, kernel->kappa*h, Vector<label>(1, 1, -1));
    s.permute(grid.sort(s.x));
    grid.pairs(s.x, s.h, sphKernel::kappa, s.fluidNbr);
    s.gradW.setSize(s.fluidNbr.nPairs());
    for (label i = 0; i < s.size(); ++i)
    {
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const scalar r = mag(s.x[i] - s.x[s.fluidNbr[k]]);
            s.gradW[k] = W.dWdr(r, h, h)/r;
        }
    }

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
