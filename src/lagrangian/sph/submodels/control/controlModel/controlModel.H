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
    Foam::controlModel

Description
    Base of the skeletal control models (Thuerey et al. 2006; seed 2.3,
    4.3; doc/method.md section 3), `control { type <name>; }` (absent:
    none, so a run is bit for bit the plain one). A model says where its
    control particles are and how fast they move at t; this class applies
    them, with w_ic = W(|x_i - x_c|, h_c)/W(0, h_c):
      force:    a_i += alpha sum_c k_c w_ic (x_c - x_i)/|x_c - x_i|
                     + beta sum_c w_ic (v_c - v_i),
                k_c = 1 - min(1, rho_c/rho0) with `coverage` (a filled
                control particle pulls no more), else 1;
      velocity: v_i <- (1 - s_i) v_i + s_i vbar_i,
                s_i = min(1, strength sum_c w_ic).
    w_d = (rho_c/rho_g)^(-epsilon) scales the contour length h0_c
    (`length contourDensity`). Control particles carry no mass and enter
    no SPH sum. keepForces, coarse and the lengths h_c in full:
    src/lagrangian/sph/README.md, "Control".

        control
        {
            type            pathLine;   // none pathLine keyFrame
            interpretation  force;      // force velocity
            attraction      20;         // alpha [m/s^2]; default 0
            velocityGain    10;         // beta [1/s]; default 0
            strength        0.5;        // velocity: s scale; default 0
            coverage        yes;
            keepForces      no;         // velocity: keep the last kick
            coarse          no;         // Shepard-smoothed v_i in place of v_i
            length          contourDensity; // fixed contour contourDensity
            h               0.01;       // fixed; default 2 x the fluid's mean h
            epsilon         0.5;        // w_d's exponent; default 1/d
            stretch         2;          // h_c in [h0_c/stretch, stretch h0_c]
        }

SourceFiles
    controlModel.C

\*---------------------------------------------------------------------------*/

#ifndef controlModel_H
#define controlModel_H

#include "dictionary.H"
#include "keywords.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "Enum.H"
#include "sphFluidState.H"
#include "sphKernelTable.H"
#include "cellGrid.H"
#include <vector>
#include <utility>

namespace Foam
{

class controlModel
{
public:

    enum class interpretation { force, velocity };
    static const Enum<interpretation> interpretationNames;

    enum class lengthType { fixed, contour, contourDensity };
    static const Enum<lengthType> lengthTypeNames;

protected:

    const dictionary dict_;
    const interpretation interpretation_;
    const scalar attraction_;
    const scalar velocityGain_;
    const scalar strength_;
    const bool coverage_;
    const bool coarse_;
    const bool keepForces_;
    const lengthType length_;
    const scalar epsilon_;
    const scalar stretch_;

    //- Control particles: origin (where each started), position,
    //  velocity, kernel length
    pointField origin_;
    pointField x_;
    vectorField U_;
    scalarField h_;

    //- Control kernel length: `h`, or twice the fluid's mean h
    scalar defaultLength(const sphFluidState& s) const
    {
        return keywords::getOrDefault<scalar>(dict_, "h", 2*average(s.h));
    }

    //- Set origins from the fluid particles nearest to p, h the default
    void startAt(const sphFluidState& s, const pointField& p);

    //- Fluid velocity smoothed by the kernel (Shepard), for `coarse`
    tmp<vectorField> smoothedVelocity
    (
        const sphFluidState& s,
        const sphKernelTable& W
    ) const;

    //- Per control particle c, (i, w_ic) of every fluid particle within
    //  its support (found in parallel over c, in a fixed order), into
    //  lists kept from step to step so that they allocate only to grow
    typedef List<std::vector<std::pair<label, scalar>>> weightLists;
    mutable weightLists weights_;
    const weightLists& weights
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const cellGrid& grid
    ) const;

    //- The fluid's density at each control particle, sum_i m_i W(r, h_c)
    tmp<scalarField> density
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const weightLists& wl
    ) const;

public:

    TypeName("controlModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        controlModel,
        dictionary,
        (const dictionary& dict, const fileName& surfaceDir),
        (dict, surfaceDir)
    );

    controlModel(const dictionary& dict, const fileName& surfaceDir);

    //- From the cloud dictionary's `control` (absent: none)
    static autoPtr<controlModel> New
    (
        const dictionary& cloudDict,
        const fileName& surfaceDir
    );

    virtual ~controlModel() = default;

    //- False for none: the cloud then skips every control call
    virtual bool active() const { return true; }

    //- Choose the control particles from the fluid at time t (a fresh
    //  start), or take the origins read back (a restart)
    virtual void initialise
    (
        const sphFluidState& s,
        const scalar t,
        const pointField& origins
    ) = 0;

    //- Positions and velocities of the control particles at time t
    virtual void move(const scalar t) = 0;

    // Access

        const pointField& origins() const { return origin_; }
        const pointField& positions() const { return x_; }
        const vectorField& velocities() const { return U_; }
        const scalarField& lengths() const { return h_; }
        interpretation form() const { return interpretation_; }

    // Application to the fluid

        //- contourDensity: scale the lengths set by move by w_d (move
        //  resets them; the grid sorted for the current lists)
        void adaptLengths
        (
            const sphFluidState& s,
            const sphKernelTable& W,
            const cellGrid& grid
        );

        //- Force interpretation: add the control accelerations to s.a
        void addAccelerations
        (
            sphFluidState& s,
            const sphKernelTable& W,
            const cellGrid& grid,
            const scalar rho0
        ) const;

        //- A model with a target surface pulls stray fluid back to it
        //  (keyFrame's `shape`); none by default
        virtual void addShapeAccelerations(sphFluidState&, const scalar) const
        {}

        //- The control's accelerations at time t: the attraction (force
        //  interpretation) and the shape term (either)
        void addForces
        (
            sphFluidState& s,
            const sphKernelTable& W,
            const cellGrid& grid,
            const scalar rho0,
            const scalar t
        ) const
        {
            if (interpretation_ == interpretation::force)
            {
                addAccelerations(s, W, grid, rho0);
            }
            addShapeAccelerations(s, t);
        }

        //- The velocity interpretation's constraint at the end of a step
        //  (constrainVelocities); false, nothing done, for force
        bool constrain
        (
            sphFluidState& s,
            const sphKernelTable& W,
            const cellGrid& grid,
            const scalar lastKick,
            const vector& g
        ) const
        {
            if (interpretation_ != interpretation::velocity) return false;
            constrainVelocities(s, W, grid, lastKick, g);
            return true;
        }

        //- Velocity interpretation: blend s.U towards the control (with
        //  keepForces, towards the control's velocity + lastKick (s.a - g))
        void constrainVelocities
        (
            sphFluidState& s,
            const sphKernelTable& W,
            const cellGrid& grid,
            const scalar lastKick,
            const vector& g
        ) const;
};

} // End namespace Foam

#endif
