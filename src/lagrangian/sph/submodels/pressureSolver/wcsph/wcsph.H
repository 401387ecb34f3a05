/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::pressureSolvers::wcsph

Description
    Weakly compressible SPH, the default (`pressureSolver { type wcsph; }`
    or no entry): the pressure follows from the density through the
    equation of state (`equationOfState { type tait|linear; c0 ..; }`, the
    fluid's rho0), the density is summed or integrated (`density
    summation|continuity`, continuity with an optional `densityDiffusion`),
    the pressure gradient is `pressureGradient monaghan|mueller2003`, and
    the integrator (`integrator { type leapfrog; CFL ..; }`) steps with the
    acoustic CFL h/(c0 + |v|max). These keywords stand at the top level of
    the cloud's properties.
    One evaluation of the accelerations per step: neighbours, h, density,
    p(rho), the walls' pressure, then pressure, viscous, wall and control
    accelerations in one pass over the pairs.

    The same operations in the same order as before the solver family, so
    every case runs as it did, bit for bit (tests/cases/wcsphBitForBit).

SourceFiles
    wcsph.C

\*---------------------------------------------------------------------------*/

#ifndef pressureSolvers_wcsph_H
#define pressureSolvers_wcsph_H

#include "pressureSolver.H"
#include "sphStepper.H"
#include "sphIntegrator.H"
#include "equationOfState.H"
#include "densityDiffusionModel.H"
#include "pairForces.H"
#include "Enum.H"

namespace Foam
{
namespace pressureSolvers
{

class wcsph
:
    public pressureSolver,
    public sphStepper
{
public:

    //- Density from the kernel sum of positions, or integrated from the
    //  continuity equation (full density at a free surface)
    enum class densityForm { summation, continuity };
    static const Enum<densityForm> densityNames;

private:

    autoPtr<equationOfState> eos_;
    autoPtr<sphIntegrator> integrator_;
    const densityForm density_;
    const sphPasses::pressureGradientForm pressureGradient_;

    //- delta-SPH diffusion in the continuity equation (`none` by default)
    autoPtr<densityDiffusionModel> densityDiffusion_;

    bool summation() const { return density_ == densityForm::summation; }

    //- Continuity: rho += dt (sum_j m_j v_ij . grad W_ij + walls +
    //  density diffusion)
    void integrateDensity(const scalar dt);

public:

    TypeName("wcsph");

    wcsph(const dictionary& dict, sphCloud& cloud);

    virtual void start();
    virtual scalar maxDeltaT() const;
    virtual void step(const scalar dt);
    virtual scalar soundSpeed() const { return eos_->c0(); }
    virtual void describe(Ostream& os) const;

    // sphStepper
    virtual void kick(const scalar dt);
    virtual void drift(const scalar dt);
    virtual void accelerations();
};

} // End namespace pressureSolvers
} // End namespace Foam

#endif
