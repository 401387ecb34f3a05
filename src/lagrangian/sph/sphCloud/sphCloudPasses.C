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

#include "sphCloud.H"
#include "gradientCorrectionModel.H"
#include "sphKernelTable.H"
#include "equationOfState.H"
#include "boundaryModel.H"
#include "shiftingModel.H"
#include "smoothingLengthModel.H"
#include "controlModel.H"
#include "patchInteractionModel.H"
#include "clockValue.H"
#include "densitySum.H"
#include "densityRate.H"
#include "motion.H"

// The passes the pressure solvers compose: each a thin call into passes/
// on the cloud's state, models and neighbourhood

template<class Call>
void Foam::sphCloud::timedControl(const Call& call)
{
    const clockValue start(true);
    call();
    controlSeconds_ += start.elapsed();
}


bool Foam::sphCloud::shifting() const
{
    return shifting_->active();
}


Foam::tmp<Foam::scalarField> Foam::sphCloud::densitySum
(
    const bool pairGradients,
    const bool walls,
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    return
        sphPasses::densitySum
        (
            state_, *W_, *boundary_, smoothingLength_->conservative(),
            pairGradients, walls, select, dRhodh
        );
}


void Foam::sphCloud::computeDensity(const bool sum)
{
    tmp<scalarField> rho = densitySum(true, sum);
    if (sum) state_.rho = rho;
}


Foam::tmp<Foam::scalarField> Foam::sphCloud::summationDensity
(
    const std::function<bool(label)>& select,
    scalarField* dRhodh
)
{
    updateNeighbours();
    return densitySum(false, true, select, dRhodh);
}


void Foam::sphCloud::addPairAccelerations
(
    const viscousTerms& v,
    const bool pressure,
    const pressureGradientForm form,
    vectorField& a
) const
{
    sphPasses::pairForces
    (
        state_, *W_, v, soundSpeed_, form,
        smoothingLength_->conservative(), pressure, a
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCloud::estimateDensity(const bool fresh, const bool sumDensity)
{
    updateNeighbours(fresh);
    if
    (
        smoothingLength_->correct
        (
            state_, *W_,
            [this]
            (
                const smoothingLengthModel::selector& select,
                scalarField* dRhodh
            )
            {
                return summationDensity(select, dRhodh);
            }
        )
    )
    {
        // New h: the lists stay if their skin covers its growth
        updateNeighbours();
    }
    computeDensity(sumDensity);
    // h and rho are new
    state_.changed();
    state_.syncGhosts();
    correctGradients();
}


void Foam::sphCloud::correctGradients()
{
    if (!gradientCorrection_->active()) return;
    // On the neighbours' current volumes; then L to the ghosts
    state_.syncGhosts();
    gradientCorrection_->correct(state_, *W_, boundary_->active(), rho0_);
    state_.changed();
    state_.syncGhosts();
}


void Foam::sphCloud::resetState()
{
    readState();
    state_.xListed.clear();
    state_.hListed.clear();
    smoothingLength_->initialise(state_);
}


void Foam::sphCloud::resume(const bool sumDensity)
{
    // Neighbours and pair gradients for the first drift
    updateNeighbours();
    computeDensity(sumDensity);
    state_.changed();
    correctGradients();
}


void Foam::sphCloud::prepareAccelerations(const bool sumDensity)
{
    if (control_->active())
    {
        timedControl([&]
        {
            control_->move(mesh_.time().value());
            smoothingLength_->setControl(control_->positions(), control_->lengths());
        });
    }
    estimateDensity(false, sumDensity);
    if (control_->active())
    {
        // The density weight of the control lengths, on the current lists
        timedControl([&]{ control_->adaptLengths(state_, *W_, neighbourhood_.grid()); });
    }
}


void Foam::sphCloud::correctWalls
(
    const equationOfState* eos,
    const vector& g,
    const bool clamp
)
{
    // The solver has set p (and eos rho) on the particles: their ghosts too
    state_.syncGhosts();
    if (boundary_->active())
    {
        boundary_->correct(state_, *W_, eos, g, clamp);
    }
}


void Foam::sphCloud::accelerations
(
    const bool pressure,
    const pressureGradientForm form
)
{
    state_.syncGhosts();
    state_.a = g_;
    if (pressure)
    {
        addPairAccelerations(viscous_, true, form, state_.a);
        if (boundary_->active())
        {
            boundary_->addAcceleration
            (
                state_, *W_, state_.a, form == pressureGradientForm::difference
            );
        }
    }
    else
    {
        addPairAccelerations(viscous_, false, form, state_.a);
    }
    if (boundary_->active())
    {
        boundary_->addViscousAcceleration(state_, *W_, viscous_, rho0_, state_.a);
    }
    if (control_->active())
    {
        timedControl([&]
        {
            control_->addForces(state_, *W_, neighbourhood_.grid(), rho0_, mesh_.time().value());
        });
    }
    if (state_.emptyDir >= 0)
    {
        state_.a.replace(state_.emptyDir, 0);
    }
    state_.changed();
}


void Foam::sphCloud::pressureAccelerations
(
    vectorField& a,
    const pressureGradientForm form
)
{
    // The ghosts are as correctWalls left them (the solver's order)
    state_.syncGhosts();
    a.setSize(state_.size());
    a = Zero;
    // No viscous coefficients: the pair pass sums the pressure term alone
    addPairAccelerations(viscousTerms(), true, form, a);
    if (boundary_->active())
    {
        boundary_->addAcceleration
        (
            state_, *W_, a, form == pressureGradientForm::difference
        );
    }
    if (state_.emptyDir >= 0)
    {
        a.replace(state_.emptyDir, 0);
    }
}


void Foam::sphCloud::kick(const scalar dt)
{
    sphPasses::kick(state_, dt);
    state_.changed();
}


void Foam::sphCloud::densityRate(scalarField& drhodt)
{
    state_.syncGhosts();
    sphPasses::densityRate(state_, *W_, *boundary_, drhodt);
}


void Foam::sphCloud::drift(const scalar dt)
{
    sphPasses::drift(state_, *walls_, dt);
    state_.changed();
}


void Foam::sphCloud::finishStep(const scalar dt, const scalar lastKick)
{
    if (control_->active())
    {
        // The step's last prepareAccelerations moved the control to t
        bool constrained = false;
        timedControl([&]
        {
            constrained = control_->constrain(state_, *W_, neighbourhood_.grid(), lastKick, g_);
        });
        if (constrained && state_.emptyDir >= 0) state_.U.replace(state_.emptyDir, 0);
    }

    if (mesh_.time().value() <= dampingEndTime_)
    {
        state_.U *= exp(-dt/dampingTimeScale_);
    }
    state_.changed();
    if (mesh_.time().writeTime())
    {
        storeParticles();
    }
}


void Foam::sphCloud::shift(const scalar dt)
{
    if (!shifting_->active()) return;
    // On the current lists and pair gradients; a shift that would cross a
    // wall is reflected like a drift
    vectorField dr;
    shifting_->shifts(state_, *W_, dt, rho0_, boundary_->active(), dr);
    sphPasses::displace(state_, *walls_, dr);
    state_.changed();
}
