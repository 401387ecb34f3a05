/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Particle shifting (shifting family, lind2012) on a 2D lattice with free
    edges, moving at U = 1 m/s, against what Fickian shifting must do:
    - a particle displaced from its lattice site is shifted back toward it
      (down the concentration gradient it made), the lattice around it
      away from it;
    - on the undisturbed lattice an inner particle is not shifted (its
      neighbourhood is symmetric) and an edge particle (kernel sum below
      `surface`) is not shifted at all, while a particle two rows in,
      inside the surface threshold, is shifted toward the edge;
    - a shift is capped at maxShift h, and none moves a particle at rest.
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "shiftingModel.H"
#include "testLattice.H"
#include "IStringStream.H"

using namespace Foam;

namespace
{

const scalar dx = 0.01, h = 1.3*dx, rho0 = 1000, dt = 1e-3;
const label side = 15;

std::unique_ptr<sphKernelTable> table()
{
    IStringStream is("type wendlandC2;");
    static autoPtr<sphKernel> kernel(sphKernel::New(dictionary(is), 2));
    return std::unique_ptr<sphKernelTable>(new sphKernelTable(*kernel));
}

autoPtr<shiftingModel> model(const string& coeffs = "")
{
    IStringStream is("type lind2012; " + coeffs);
    return shiftingModel::New(dictionary(is));
}

//- The lattice moving at (1, 0), rho0 everywhere; particle `moved` (by
//  its id) displaced by d first
sphFluidState lattice(const sphKernelTable& W, const label moved = -1, const vector& d = Zero)
{
    sphFluidState s = squareLattice(side, dx, rho0*dx*dx, h, W);
    s.emptyDir = 2;
    s.rho = rho0;
    s.U = vector(1, 0, 0);
    if (moved >= 0)
    {
        forAll(s.id, i) if (s.id[i] == moved) s.x[i] += d;
        buildLists(s, W, h);
    }
    return s;
}

label byId(const sphFluidState& s, const label id)
{
    forAll(s.id, i) if (s.id[i] == id) return i;
    return -1;
}

const label centre = (side/2)*side + side/2;

} // End anonymous namespace


TEST(shifting, noneIsInactive)
{
    IStringStream is("");
    EXPECT_FALSE(shiftingModel::New(dictionary(is))->active());
}


TEST(shifting, displacedParticleIsShiftedBack)
{
    const auto W = table();
    const vector d(0.2*dx, 0.1*dx, 0);
    const sphFluidState s = lattice(*W, centre, d);
    vectorField dr;
    model()->shifts(s, *W, dt, rho0, false, dr);
    const vector back = dr[byId(s, centre)];
    // Against the displacement, and mostly along it
    EXPECT_LT(back & d, -0.9*mag(back)*mag(d));
    // Its right-hand neighbour, now closer, is pushed away (+x)
    EXPECT_GT(dr[byId(s, centre + 1)].x(), 0);
}


TEST(shifting, latticeInsideStaysEdgeUnshiftedNearEdgeOutward)
{
    const auto W = table();
    const sphFluidState s = lattice(*W);
    vectorField dr;
    model()->shifts(s, *W, dt, rho0, false, dr);
    const scalar scale = 2*h*1*dt/dx;       // A h |u| dt over a gradient scale
    EXPECT_LT(mag(dr[byId(s, centre)]), 1e-12*scale);
    // The bottom edge row's middle particle: its kernel sum is below 0.95
    EXPECT_EQ(mag(dr[byId(s, side/2)]), 0);
    // The particle of the third row sees the edge within its support
    // (kernel sum above 0.95) and is shifted toward it, along -y
    const label third = 2*side + side/2;
    const vector v = dr[byId(s, third)];
    EXPECT_LT(v.y(), 0);
    EXPECT_LT(mag(v.x()), 1e-12*scale);
}


TEST(shifting, cappedAndNoneAtRest)
{
    const auto W = table();
    sphFluidState s = lattice(*W, centre, vector(0.3*dx, 0, 0));
    vectorField dr;
    // A huge step: the cap holds it to maxShift h
    model("maxShift 0.05;")->shifts(s, *W, 1e3, rho0, false, dr);
    EXPECT_NEAR(mag(dr[byId(s, centre)]), 0.05*h, 1e-12*h);
    s.U = Zero;
    model()->shifts(s, *W, dt, rho0, false, dr);
    EXPECT_EQ(max(mag(dr)), 0);
}
