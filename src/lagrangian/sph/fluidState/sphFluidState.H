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
    Foam::sphFluidState

Description
    The cloud's particle state as contiguous arrays (structure of arrays),
    which every SPH loop reads: fluid particles, their neighbour lists, and
    the boundary particles sampled on the walls. The OpenFOAM particles of
    the cloud are filled from and written back to it at read/write times.

\*---------------------------------------------------------------------------*/

#ifndef sphFluidState_H
#define sphFluidState_H

#include "pointField.H"
#include "scalarField.H"
#include "vectorField.H"
#include "labelList.H"
#include "DynamicList.H"
#include "SubField.H"
#include "symmTensorField.H"
#include "HashTable.H"
#include "neighbourList.H"
#include "haloExchange.H"

namespace Foam
{

class sphFluidState
{
public:

    // Geometry of the run

        //- 2 or 3
        label nDim = 3;

        //- Direction kept fixed in 2D (-1 in 3D) and its mid-plane value
        label emptyDir = -1;
        scalar midPlane = 0;

    // Fluid particles

        pointField x;
        vectorField U;
        vectorField a;
        scalarField rho;
        scalarField p;
        scalarField h;
        scalarField m;
        labelList id;

        //- Grad-h factors Omega_i (conservative variable h; else empty)
        scalarField omega;

        //- Kernel-gradient corrections L_i (gradientCorrection; else empty)
        symmTensorField L;

        //- Per-particle fields a pressure solver carries from step to step
        //  (an implicit solver's warm starts), by name: permuted with the
        //  rest, written with the particles, read back on a restart
        HashTable<scalarField> carried;

        //- Fluid neighbours (excluding self) and boundary neighbours: all
        //  pairs within listKappa h_ij, which exceeds the kernel's support
        //  by a skin (Verlet lists; pairs past the support add exactly 0)
        neighbourList fluidNbr;
        neighbourList wallNbr;
        scalar listKappa = 0;

        //- Positions and h when the lists were built (empty: build them)
        pointField xListed;
        scalarField hListed;

        //- Per fluid pair k: (dW/dr)/r at h_ij, so grad W_ij = gradW[k] r_ij.
        //  Filled with the density sum, so the force loops of every model
        //  need no square root or kernel lookup
        DynamicList<scalar> gradW;

    // Boundary particles (static)

        pointField xb;
        scalarField hb;

        //- The mass each boundary particle stands for (Akinci: psi)
        scalarField mb;

        //- Pressure and density of boundary particles, where the model
        //  gives them (Adami et al. 2012)
        scalarField pb;
        scalarField rhob;

        //- The wall's own velocity at each boundary particle: the no-slip
        //  condition's u_w (the walls rest today: zero, sized with xb)
        vectorField Uw;


    // Ghosts: periodic images of fluid particles (periodicHalo) and the
    // particles of other processors within reach (processorHalo), stored
    // after the fluid

        //- The fluid particles are [0, nFluid); ghost k is at nFluid + k
        label nFluid = 0;

        //- Ghost k stands for particle ghostSource[k] (-1: another
        //  processor's), ghostShift[k] away (its periodic shift)
        labelList ghostSource;
        vectorField ghostShift;

        //- The ghosts hold their particles' state as it is: cleared by
        //  changed(), set by a refresh (see syncGhosts)
        bool ghostsCurrent = false;

        //- Another processor's ghosts: their slots and what is sent
        haloExchange halo;

        //- Parallel runs: each fluid particle's cell on this processor
        //  (-1 unknown), so leaving it is found cheaply
        labelList cell;


    //- The fluid particles (not their ghosts): what every loop updates
    label size() const { return nFluid; }

    label nGhosts() const { return ghostShift.size(); }

    // The field registry: the per-particle fields listed once. Every pass
    // over all of them (resize, copy, permute, migrate, ghosts) and the
    // cloud's particle read/write go through these

        //- f(U, a, rho, p, h, m, id): what an sphParticle stores besides
        //  its position, in its order (sphParticle::withFields)
        template<class F>
        void withParticleFields(const F& f) { f(U, a, rho, p, h, m, id); }
        template<class F>
        void withParticleFields(const F& f) const { f(U, a, rho, p, h, m, id); }

        //- f(x, the particle fields, omega, L): every field a ghost holds
        template<class F>
        void withFields(const F& f)
        {
            withParticleFields([&](auto&... pf) { f(x, pf..., omega, L); });
        }
        template<class F>
        void withFields(const F& f) const
        {
            withParticleFields([&](const auto&... pf) { f(x, pf..., omega, L); });
        }

    //- n particles, every field zero (omega, a model's, left empty)
    void setSize(const label n)
    {
        x.setSize(n, Zero);
        withParticleFields([n](auto&... f) { (f.setSize(n, Zero), ...); });
        nFluid = n;
        ghostSource.clear();
        ghostShift.clear();
        ghostsCurrent = false;
        halo.clear();
        cell.clear();
    }

    //- Visit every per-particle field a particle carries when it moves
    //  to another processor (those a model does not use are empty)
    template<class Visit>
    void forEachField(const Visit& visit)
    {
        withFields([&](auto&... f) { (visit(f), ...); });
        for (const word& name : carried.sortedToc()) visit(carried[name]);
        visit(cell);
    }

    //- The fluid particles of s (not its ghosts), every field in use
    void copyFluid(const sphFluidState& s)
    {
        const label n = s.size();
        nFluid = n;
        const auto part = [n](auto& f, const auto& g)
        {
            using T = typename std::decay_t<decltype(g)>::value_type;
            if (g.size() >= n) f = SubList<T>(g, n); else f.clear();
        };
        withFields([&](auto&... f)
        {
            s.withFields([&](const auto&... g) { (part(f, g), ...); });
        });
        cell = s.cell.size() == n ? s.cell : labelList();
        carried.clear();
        forAllConstIters(s.carried, iter)
        {
            carried.set(iter.key(), scalarField(SubField<scalar>(iter.val(), n)));
        }
    }

    //- The fluid particles alone: every per-particle array cut to nFluid
    void dropGhosts()
    {
        ghostsCurrent = false;
        halo.clear();
        if (!nGhosts()) return;
        forEachField([this](auto& f) { if (f.size() > nFluid) f.setSize(nFluid); });
        ghostSource.clear();
        ghostShift.clear();
    }

    //- A field's periodic ghosts copied from their particles (a field in
    //  use: at least fluid-sized; sized to fluid + ghosts first)
    template<class Type>
    void toLocalGhosts(List<Type>& f) const
    {
        const label ng = nGhosts();
        if (!ng || f.size() < nFluid) return;
        f.setSize(nFluid + ng);
        for (label k = 0; k < ng; ++k)
        {
            if (ghostSource[k] >= 0) f[nFluid + k] = f[ghostSource[k]];
        }
    }

    //- A field's ghost entries from the particles they stand for, here
    //  and on the other processors (collective in parallel)
    template<class Type>
    void toGhosts(List<Type>& f) const
    {
        toLocalGhosts(f);
        halo.exchange(nFluid, nFluid + nGhosts(), f);
    }

    //- Every ghost's state from its particle's (translations: the
    //  velocity is the same, the position shifted); one message per
    //  processor pair
    void refreshGhosts()
    {
        ghostsCurrent = true;
        if (!nGhosts() && !halo.active()) return;
        withFields([this](auto&... f)
        {
            (toLocalGhosts(f), ...);
            halo.exchange(nFluid, nFluid + nGhosts(), f...);
        });
        // Both kinds arrive unshifted
        for (label k = 0; k < nGhosts(); ++k) x[nFluid + k] += ghostShift[k];
        // Not the carried fields: a solver's own state, read per particle
    }

    //- A particle field was written: the ghosts no longer hold it. Every
    //  pass or solver that writes one says so, unconditionally (the flag
    //  must be the same on every processor: a refresh is collective)
    void changed() { ghostsCurrent = false; }

    //- The one place that decides when the ghosts are refreshed (in
    //  parallel an exchange): before a pass that reads its neighbours,
    //  and only when a particle field was written since the last refresh
    void syncGhosts()
    {
        if (!ghostsCurrent) refreshGhosts();
    }

    //- Ghosts for the fluid particles (after dropGhosts): source -1 for
    //  another processor's, placed by the halo's slots
    void setGhosts(labelList&& source, vectorField&& shift)
    {
        ghostSource = std::move(source);
        ghostShift = std::move(shift);
        refreshGhosts();
    }

    //- Reorder the fluid arrays (no ghosts): new[k] = old[order[k]] (in
    //  parallel: done at every neighbour-list build); the lists must be
    //  built again
    void permute(const labelList& order)
    {
        auto reorder = [&order](auto& f)
        {
            typename std::decay<decltype(f)>::type old(f);
            const label n = order.size();
            #pragma omp parallel for schedule(static)
            for (label k = 0; k < n; ++k) f[k] = old[order[k]];
        };
        // Every field in use (a model's own empty ones are skipped)
        forEachField([&](auto& f) { if (f.size() == order.size()) reorder(f); });
        ghostsCurrent = false;
        xListed.clear();
        hListed.clear();
    }

    //- Total fluid mass
    scalar totalMass() const { return sum(SubList<scalar>(m, nFluid)); }

    //- Index of the fluid particle nearest to each point (a scan of all:
    //  for the few control and skeleton points)
    labelList nearest(const pointField& points) const
    {
        labelList k(points.size(), -1);
        forAll(points, c)
        {
            scalar d2 = VGREAT;
            for (label i = 0; i < nFluid; ++i)
            {
                const scalar r2 = magSqr(x[i] - points[c]);
                if (r2 < d2) { d2 = r2; k[c] = i; }
            }
        }
        return k;
    }
};

} // End namespace Foam

#endif
