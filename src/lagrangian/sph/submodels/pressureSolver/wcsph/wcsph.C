/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "wcsph.H"
#include "keywords.H"
#include "readEnum.H"
#include "smoothingLengthModel.H"
#include "sphCloud.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace pressureSolvers
{
    defineTypeNameAndDebug(wcsph, 0);
    addToRunTimeSelectionTable(pressureSolver, wcsph, dictionary);
}
}


const Foam::Enum<Foam::pressureSolvers::wcsph::densityForm>
Foam::pressureSolvers::wcsph::densityNames
({
    { densityForm::summation, "summation" },
    { densityForm::continuity, "continuity" },
});


namespace
{
    // The equation of state, given the fluid's rest density
    Foam::autoPtr<Foam::equationOfState> newEos(const Foam::sphCloud& cloud)
    {
        const Foam::dictionary& given =
            Foam::keywords::subDict(cloud.dict(), "equationOfState");
        Foam::dictionary d(given);
        d.set("rho0", cloud.rho0());
        Foam::autoPtr<Foam::equationOfState> eos(Foam::equationOfState::New(d));
        Foam::keywords::readThrough(d, given);
        return eos;
    }
}


Foam::pressureSolvers::wcsph::wcsph(const dictionary& dict, sphCloud& cloud)
:
    pressureSolver(dict, cloud),
    eos_(newEos(cloud)),
    integrator_(sphIntegrator::New(keywords::subDict(cloud.dict(), "integrator"))),
    density_
    (
        readEnum(densityNames, "density", cloud.dict(), densityForm::summation)
    ),
    pressureGradient_
    (
        readEnum
        (
            sphPasses::pressureGradientNames, "pressureGradient", cloud.dict(),
            sphPasses::pressureGradientForm::monaghan
        )
    ),
    densityDiffusion_
    (
        densityDiffusionModel::New
        (
            keywords::optionalDict(cloud.dict(), "densityDiffusion"), eos_()
        )
    )
{
    const dictionary& cd = cloud.dict();
    if (densityDiffusion_->active() && density_ != densityForm::continuity)
    {
        FatalIOErrorInFunction(cd)
            << "densityDiffusion " << densityDiffusion_->type() << " acts on"
            << " the continuity equation: give density continuity, or"
            << " densityDiffusion { type none; } with density summation"
            << exit(FatalIOError);
    }
    if
    (
        cloud.smoothingLength().conservative()
     && (
            !summation()
         || pressureGradient_ != sphPasses::pressureGradientForm::monaghan
        )
    )
    {
        FatalIOErrorInFunction(cd)
            << "smoothingLength " << cloud.smoothingLength().type() << " is the"
            << " conservative variable-h form: it needs density summation and"
            << " pressureGradient monaghan" << exit(FatalIOError);
    }
    cloud.setSoundSpeed(eos_->c0());
    // WCSPH's lists reach 10 % past the support: a step moves a particle
    // a fraction of h, so a list lasts several steps
    cloud.defaultNeighbourSkin(0.1);
}


void Foam::pressureSolvers::wcsph::start()
{
    if (cloud_.freshStart())
    {
        accelerations();
    }
    else
    {
        cloud_.resume(summation());
    }
}


Foam::scalar Foam::pressureSolvers::wcsph::maxDeltaT() const
{
    return
        integrator_->limits().maxDeltaT
        (
            cloud_.state(), eos_->c0(), cloud_.viscous().nuStep()
        );
}


void Foam::pressureSolvers::wcsph::step(const scalar dt)
{
    integrator_->step(*this, dt);
    // The next step's density is summed at the shifted positions
    cloud_.shift(dt);
    cloud_.finishStep(dt, integrator_->lastKick(dt));
}


void Foam::pressureSolvers::wcsph::describe(Ostream& os) const
{
    os  << "    pressureSolver wcsph: equationOfState " << eos_->type()
        << " (c0 " << eos_->c0() << "), density "
        << densityNames[density_]
        << ", integrator " << integrator_->type()
        << ", neighbourSkin " << cloud_.neighbourSkin() << endl;
}


void Foam::pressureSolvers::wcsph::kick(const scalar dt)
{
    cloud_.kick(dt);
}


void Foam::pressureSolvers::wcsph::integrateDensity(const scalar dt)
{
    scalarField drhodt;
    cloud_.densityRate(drhodt);
    sphFluidState& s = cloud_.fluid();
    if (densityDiffusion_->active())
    {
        densityDiffusion_->addRate(s, cloud_.g(), drhodt);
    }
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i) s.rho[i] += dt*drhodt[i];
    s.changed();
}


void Foam::pressureSolvers::wcsph::drift(const scalar dt)
{
    // Density is a position-like variable: it moves with the half-step
    // velocity on the neighbour lists of the start of the step
    if (!summation()) integrateDensity(dt);
    cloud_.drift(dt);
}


void Foam::pressureSolvers::wcsph::accelerations()
{
    cloud_.prepareAccelerations(summation());
    sphFluidState& s = cloud_.fluid();
    eos_->correct(s.rho, s.p);
    s.changed();
    cloud_.correctWalls(eos_.get(), cloud_.g());
    cloud_.accelerations(true, pressureGradient_);
}
