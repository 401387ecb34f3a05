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
    Foam::sphCloud

Description
    The OpenFOAM Cloud of SPH fluid particles (seed ch. 2.2) of rest
    density `rho0` (a keyword of the fluid; cases that give it only in
    equationOfState still run): it reads and writes the particles, owns the
    submodels chosen by `type` in constant/<cloudName>Properties (kernel,
    viscosity, boundary, smoothingLength, shifting, control,
    patchInteraction, cloudFunctions) and offers the
    passes of a step to the pressure solver (pressureSolver.H), which
    orders them and owns its own physics (wcsph: equation of state,
    density form, pressure-gradient form, integrator). The SPH loops run
    on sphFluidState's arrays, near neighbours found by sphNeighbourhood,
    the loops themselves in passes/. A 2D mesh (one cell thick with empty
    patches) gives a 2D run. `damping { endTime; timeScale; }` settles a
    scene at rest first; `kernelSymmetrisation meanLength|meanKernel`
    chooses how pairs with different h are symmetrised (sphKernelTable.H).

SourceFiles
    sphCloud.C
    sphCloudPasses.C
    sphCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloud_H
#define sphCloud_H

#include "Cloud.H"
#include "sphParticle.H"
#include "IOdictionary.H"
#include "fvMesh.H"
#include "sphFluidState.H"
#include "sphNeighbourhood.H"
#include "pairForces.H"
#include "viscousTerms.H"
#include "wallMesh.H"

namespace Foam
{

// The models the cloud owns (their headers: where they are used)
class sphKernel;
class sphKernelTable;
class equationOfState;
class viscosityModel;
class boundaryModel;
class shiftingModel;
class gradientCorrectionModel;
class smoothingLengthModel;
class controlModel;
class patchInteractionModel;
class cloudFunctionList;

class sphCloud
:
    public Cloud<sphParticle>
{
public:

    using pressureGradientForm = sphPasses::pressureGradientForm;

private:

    const fvMesh& mesh_;
    IOdictionary dict_;
    const vector g_;

    //- The fluid's rest density
    const scalar rho0_;

    //- Sound speed of the artificial viscosity (the solver's: c0 for WCSPH)
    scalar soundSpeed_;

    //- No accelerations were read: a fresh start, not a restart
    bool fresh_;

    sphFluidState state_;

    //- The whole case's mesh (parallel: the undecomposed one), for the
    //  walls and the cyclic planes
    wallMesh wallMesh_;

    //- Grid, Verlet lists, ghosts and migration
    sphNeighbourhood neighbourhood_;

    autoPtr<sphKernel> kernel_;
    autoPtr<sphKernelTable> W_;
    PtrList<viscosityModel> viscosity_;

    //- The selected viscosity models' summed coefficients (constant)
    viscousTerms viscous_;
    autoPtr<boundaryModel> boundary_;
    autoPtr<smoothingLengthModel> smoothingLength_;
    autoPtr<controlModel> control_;
    autoPtr<patchInteractionModel> walls_;

    //- Particle shifting at the end of each step (`none` by default)
    autoPtr<shiftingModel> shifting_;

    //- Kernel-gradient correction of the pair pass (`none` by default)
    autoPtr<gradientCorrectionModel> gradientCorrection_;

    //- Optional settling (dynamic relaxation): velocities decay with time
    //  scale dampingTimeScale_ until dampingEndTime_, so a column released
    //  from an uncompressed lattice comes to rest without a long acoustic
    //  ring-down. `damping { endTime 1; timeScale 0.02; }`
    scalar dampingEndTime_;
    scalar dampingTimeScale_;

    //- Particles found outside the mesh at write times (must stay 0)
    label nLost_;

    //- Wall seconds spent in the control model (its cost, printed)
    scalar controlSeconds_;

    //- What the run reports and writes beside the physics
    autoPtr<cloudFunctionList> functions_;

    //- The carried fields of the particles last stored (those in the
    //  mesh, after a parallel run's migration), written with them
    HashTable<scalarField> storedCarried_;

    // Private member functions

        //- Run a control call, adding its wall time to controlSeconds_
        template<class Call>
        void timedControl(const Call& call);

        //- Fill the arrays from the particles read
        void readState();

        //- Set 2D/3D from the mesh
        void setGeometry();

        //- Kernel lengths in range: support inside the tank, mean h/dx in
        //  [0.25, 8] for fluid spacing dx; FatalIOError naming h otherwise
        void checkLengths(const scalar dx) const;

        //- The neighbour lists, rebuilt when forced or when the skin may
        //  be used up
        void updateNeighbours(const bool force = false)
        {
            // A kernel-length model may have written h (its trial lengths)
            state_.changed();
            neighbourhood_.update(state_, *boundary_.get(), force);
        }

        //- Sum_j m_j W_ij (+ walls, when walls) into a new field, where
        //  select(i) holds; with pairGradients also the per-pair (dW/dr)/r
        //  the force passes reuse (sphPasses::densitySum)
        tmp<scalarField> densitySum
        (
            const bool pairGradients,
            const bool walls,
            const std::function<bool(label)>& select = nullptr,
            scalarField* dRhodh = nullptr
        );

        //- Pair kernel gradients and, with sum, the summation density
        void computeDensity(const bool sum);

        //- The kernel-gradient corrections at the current lists (and to
        //  the ghosts), when a correction is selected
        void correctGradients();

        //- Summation density at the current h into a new field, at the
        //  listed particles only (nullptr: all), with its h-derivative if
        //  asked; the state's untouched
        tmp<scalarField> summationDensity
        (
            const std::function<bool(label)>& select = nullptr,
            scalarField* dRhodh = nullptr
        );

        //- a += the pair pass's terms: every viscosity model in v and,
        //  with pressure, the pressure term in form (sphPasses::pairForces)
        void addPairAccelerations
        (
            const viscousTerms& v,
            const bool pressure,
            const pressureGradientForm form,
            vectorField& a
        ) const;

public:

    sphCloud
    (
        const word& cloudName,
        const fvMesh& mesh,
        const vector& g
    );

    ~sphCloud();

    sphCloud(const sphCloud&) = delete;
    void operator=(const sphCloud&) = delete;


    //- The fluid's rho0 in a cloud's properties, or equationOfState's
    //  where only it gives one; FatalIOError when missing, not positive,
    //  or contradicted (sphInit seeds with it too)
    static scalar restDensity(const dictionary& dict);


    // Access

        const sphFluidState& state() const { return state_; }
        //- The state, for the pressure solver's own fields (p, U): marks
        //  the ghosts stale; a solver that keeps the reference and writes
        //  through it later says so again (state.changed())
        sphFluidState& fluid() { state_.changed(); return state_; }
        const sphKernel& kernel() const { return *kernel_.get(); }
        const sphKernelTable& kernelTable() const { return *W_.get(); }
        const IOdictionary& dict() const { return dict_; }
        const fvMesh& mesh() const { return mesh_; }
        scalar rho0() const { return rho0_; }
        const vector& g() const { return g_; }
        const viscousTerms& viscous() const { return viscous_; }
        const boundaryModel& boundary() const { return *boundary_.get(); }
        const smoothingLengthModel& smoothingLength() const { return *smoothingLength_.get(); }
        bool freshStart() const { return fresh_; }
        const controlModel& control() const { return *control_.get(); }
        const sphNeighbourhood& neighbourhood() const { return neighbourhood_; }
        cloudFunctionList& functions() { return *functions_.get(); }
        label nDim() const { return state_.nDim; }
        label nLost() const { return returnReduce(nLost_, sumOp<label>()); }
        label nListBuilds() const { return neighbourhood_.nBuilds(); }
        scalar controlSeconds() const { return controlSeconds_; }


    // The passes of a step (the pressure solver orders them)

        //- The artificial viscosity's sound speed (0: none given)
        void setSoundSpeed(const scalar c) { soundSpeed_ = c; }

        //- The Verlet skin when the dictionary gives none (a pressure
        //  solver's default; before the first lists are built)
        void defaultNeighbourSkin(const scalar skin);

        scalar neighbourSkin() const { return neighbourhood_.skin(); }

        //- A restart: neighbour lists and pair gradients at the state read
        void resume(const bool sumDensity = true);

        //- Control moved to the current time, then neighbours, h and
        //  density at the current positions
        void prepareAccelerations(const bool sumDensity = true);

        //- The wall particles' state from the fluid pressure (adami2012's
        //  extrapolation with body force g; wall density from eos, or
        //  rho0 without one)
        void correctWalls
        (
            const equationOfState* eos,
            const vector& g,
            const bool clamp = true
        );

        //- a = g + viscous + control forces (+ pressure and wall pressure
        //  from the current p, when pressure)
        void accelerations
        (
            const bool pressure,
            const pressureGradientForm form = pressureGradientForm::monaghan
        );

        //- a = the pressure and wall-pressure accelerations of the current
        //  p alone (an implicit solver's iterations: p an increment), right
        //  after correctWalls (which brought the ghosts up to date)
        void pressureAccelerations
        (
            vectorField& a,
            const pressureGradientForm form = pressureGradientForm::monaghan
        );

        //- The solver's per-particle field `name`, carried through
        //  permutations and writes (state.carried); made on first use,
        //  from lagrangian/<cloud>/<name> at the start time if there
        //  (matched by origId), else zero
        scalarField& carried(const word& name);

        //- The continuity equation's rate, sum_j m_j v_ij . grad W_ij
        //  (+ walls), on the current lists and pair gradients
        void densityRate(scalarField& drhodt);

        //- The end of a step: control's velocity constraint, damping, the
        //  particles stored at write times. lastKick: the time the step's
        //  last kick gave s.a (leapfrog dt/2; 0 if s.a is not in U yet)
        void finishStep(const scalar dt, const scalar lastKick);

        //- The shifting model's shift of every fluid particle for a step
        //  dt, on the current lists (the solver calls it where its step
        //  allows; the density is then the pre-shift one until the next
        //  estimate)
        void shift(const scalar dt);

        bool shifting() const;

        //- Velocity update v += dt a
        void kick(const scalar dt);

        //- Position update x += dt v with wall reflection
        void drift(const scalar dt);

        //- Neighbours, smoothing lengths and density at the current
        //  positions (fresh: lists rebuilt even if still valid)
        void estimateDensity(const bool fresh = false, const bool sumDensity = true);

        //- Back to the particles as read (or last stored), the
        //  smoothing-length model restarted: repeated static estimates
        //  then each start from the same state
        void resetState();



    // Diagnostics

        //- max(rho/rho0 - 1): the largest compression
        scalar maxDensityError() const;
        scalar kineticEnergy() const;

        //- max|U| over the fluid particles
        scalar maxSpeed() const;
        scalar totalMass() const { return returnReduce(state_.totalMass(), sumOp<scalar>()); }

        //- Fluid particles on all processors
        label nParticles() const { return returnReduce(state_.size(), sumOp<label>()); }
        label nBoundary() const { return state_.xb.size(); }

        //- Parallel: ghosts from other processors here, values sent per
        //  exchange (all processors), particles migrated so far
        label nHalo() const { return returnReduce(state_.halo.nReceived(), sumOp<label>()); }
        label nMigrated() const { return neighbourhood_.nMigrated(); }
        double haloBytes() const { return returnReduce(state_.halo.bytesSent(), sumOp<double>()); }
        label haloExchanges() const { return state_.halo.nExchanges(); }


    // I-O

        //- Copy the arrays back into the cloud's particles (write times)
        void storeParticles();

        //- Write the carried fields of the particles stored
        void writeCarried() const;

        //- The particles' fields, the control particles' origins and the
        //  cloud functions' output: everything a write time holds,
        //  written by runTime.write()
        virtual void writeFields() const;

        //- The control particles' starting points, which a restart reads,
        //  as uniform/<name>ControlOrigins, if there is control
        void writeControlOrigins() const;
};

} // End namespace Foam

#endif
