/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    The density diffusion terms (densityDiffusion family) on a 2D lattice
    with free edges, against properties of the continuous operators they
    discretise:
    - molteni is delta h c0 times a Laplacian: on rho = rho0 (1 + a r^2)
      an inner particle's rate is delta h c0 4 a rho0, within 1.5 % at
      h = 1.5 dx (at 1.3 dx the lattice's kernel sums fall short, as the
      gradient's do);
    - antuono vanishes for any linear density field, at the free edges
      too (its renormalised gradient is exact there), where molteni does
      not;
    - fourtakas vanishes for the hydrostatic density of a linear equation
      of state, at the free edges too, where molteni does not.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "densityDiffusionModel.H"
#include "equationOfState.H"
#include "testLattice.H"
#include "IStringStream.H"

using namespace Foam;

namespace
{

const scalar dx = 0.01, h = 1.5*dx, rho0 = 1000, c0 = 20, delta = 0.1;
const label side = 15;

//- A side x side lattice of masses rho0 dx^2 with lists; rho set by f(x)
template<class Field>
sphFluidState lattice(const sphKernelTable& W, const Field& f)
{
    sphFluidState s = squareLattice(side, dx, rho0*dx*dx, h, W);
    s.emptyDir = 2;
    forAll(s.x, i) s.rho[i] = f(s.x[i]);
    return s;
}

scalarField rate(const word& type, const sphFluidState& s, const vector& g)
{
    IStringStream is("type " + type + "; delta 0.1;");
    IStringStream eosIs("type linear; rho0 1000; c0 20;");
    const autoPtr<equationOfState> eos(equationOfState::New(dictionary(eosIs)));
    const autoPtr<densityDiffusionModel> model
    (
        densityDiffusionModel::New(dictionary(is), *eos)
    );
    scalarField drhodt(s.size(), Zero);
    model->addRate(s, g, drhodt);
    return drhodt;
}

//- Particles of the lattice's outer two rows and columns (truncated support)
bool onEdge(const point& x)
{
    const scalar far = (side - 1)*dx;
    return min(min(x.x(), far - x.x()), min(x.y(), far - x.y())) < 2*dx - SMALL;
}

std::unique_ptr<sphKernelTable> table()
{
    IStringStream is("type wendlandC2;");
    static autoPtr<sphKernel> kernel(sphKernel::New(dictionary(is), 2));
    return std::unique_ptr<sphKernelTable>(new sphKernelTable(*kernel));
}

} // End anonymous namespace


TEST(densityDiffusion, molteniIsALaplacian)
{
    const auto W = table();
    const point c((side - 1)/2*dx, (side - 1)/2*dx, 0);
    const scalar a = 1;  // 1/m^2: rho varies by 0.07 % over a kernel
    const sphFluidState s =
        lattice(*W, [&](const point& x) { return rho0*(1 + a*magSqr(x - c)); });
    const scalarField D = rate("molteni", s, Zero);
    const scalar exact = delta*h*c0*4*a*rho0;
    scalar worst = 0;
    label n = 0;
    forAll(s.x, i)
    {
        if (mag(s.x[i] - c) > 3*dx) continue;
        worst = max(worst, mag(D[i]/exact - 1));
        ++n;
    }
    Info<< "    molteni on rho0 (1 + a r^2): " << n << " inner particles, worst "
        << worst << " of delta h c0 laplacian" << endl;
    EXPECT_GT(n, 20);
    EXPECT_LT(worst, 0.015);
}


TEST(densityDiffusion, antuonoVanishesForALinearField)
{
    const auto W = table();
    const sphFluidState s = lattice
    (
        *W, [](const point& x) { return rho0*(1 + 0.01*x.y() + 0.005*x.x()); }
    );
    const scalarField A = rate("antuono", s, Zero);
    const scalarField M = rate("molteni", s, Zero);
    // The scale of a rate: delta h c0 times the field's gradient over h
    const scalar scale = delta*c0*rho0*0.01;
    scalar worstA = 0, leastEdgeM = GREAT;
    forAll(s.x, i)
    {
        worstA = max(worstA, mag(A[i]));
        if (onEdge(s.x[i])) leastEdgeM = min(leastEdgeM, mag(M[i]));
    }
    Info<< "    linear field: antuono's largest |rate| " << worstA/scale
        << ", molteni's at the edges at least " << leastEdgeM/scale
        << " (of delta c0 |grad rho|)" << endl;
    EXPECT_LT(worstA, 1e-9*scale);
    // Molteni diffuses a linear field out through a free edge: the check
    // above would catch a gradient term that did nothing
    EXPECT_GT(leastEdgeM, 1e-3*scale);
}


TEST(densityDiffusion, fourtakasKeepsAHydrostaticColumn)
{
    const auto W = table();
    const vector g(0, -9.81, 0);
    const scalar H = side*dx;
    // The linear state's hydrostatic density, rho0 + rho0 g (H - y)/c0^2
    const sphFluidState s = lattice
    (
        *W, [&](const point& x) { return rho0 + rho0*9.81*(H - x.y())/sqr(c0); }
    );
    const scalarField F = rate("fourtakas", s, g);
    const scalarField M = rate("molteni", s, g);
    const scalar scale = delta*c0*rho0*9.81/sqr(c0);
    scalar worstF = 0, worstM = 0;
    forAll(s.x, i)
    {
        worstF = max(worstF, mag(F[i]));
        worstM = max(worstM, mag(M[i]));
    }
    Info<< "    hydrostatic column: fourtakas's largest |rate| " << worstF/scale
        << ", molteni's " << worstM/scale << " (of delta c0 rho0 g/c0^2)" << endl;
    EXPECT_LT(worstF, 1e-9*scale);
    EXPECT_GT(worstM, 0.1*scale);
}
