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
    Foam::sphNeighbourhood

Description
    Who is near whom: the cell grid, the Verlet lists with their skin
    (`neighbourSkin`, a fraction of the kernel support), the ghosts
    (periodic images through cyclic patches, other processors' particles)
    and the migration of particles between processors. The lists are
    rebuilt only when motion and growth of h could have used the skin up.

SourceFiles
    sphNeighbourhood.C

\*---------------------------------------------------------------------------*/

#ifndef sphNeighbourhood_H
#define sphNeighbourhood_H

#include "fvMesh.H"
#include "sphFluidState.H"
#include "cellGrid.H"
#include "periodicHalo.H"
#include "processorHalo.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

namespace Foam
{

class boundaryModel;

class sphNeighbourhood
{
    const fvMesh& mesh_;
    const boundBox domain_;

    //- The fluid's cell grid, sorted at each list build
    cellGrid grid_;

    //- Cyclic patches: the fluid's periodic images (ghosts)
    periodicHalo periodic_;

    //- Parallel: migration and the other processors' particles (ghosts)
    processorHalo processors_;

    //- The grid of all ghosts
    cellGrid ghostGrid_;

    //- The lists reach (1 + skin) times the kernel support
    scalar skin_;

    //- Times the lists were built
    label nBuilds_;

    //- Cell search with face planes (cheap, exact for convex cells); the
    //  mesh's tet-based tree is the fallback
    mutable autoPtr<indexedOctree<treeDataCell>> cellTree_;

    //- The periodic images and other processors' particles within reach
    //  as ghosts, each particle's ghost neighbours after its own
    void addGhosts(sphFluidState& s, const boundaryModel& boundary);

public:

    //- The mesh of this processor and the whole case's (the cyclic planes)
    sphNeighbourhood(const fvMesh& mesh, const polyMesh& caseMesh);

    sphNeighbourhood(const sphNeighbourhood&) = delete;
    void operator=(const sphNeighbourhood&) = delete;


    //- The skin the walls are laid out for before the pressure solver
    //  sets its own (wcsph 0.1, the implicit solvers 0)
    static constexpr scalar layoutSkin = 0.1;

    //- The mesh's bounds, which the cell grid covers
    const boundBox& domain() const { return domain_; }

    //- `neighbourSkin` from dict, default skin (a pressure solver's);
    //  FatalIOError outside [0, 1]. Sets the state's list reach
    void setSkin(const dictionary& dict, const scalar skin, sphFluidState& s);

    scalar skin() const { return skin_; }
    label nBuilds() const { return nBuilds_; }
    const cellGrid& grid() const { return grid_; }
    const periodicHalo& periodic() const { return periodic_; }
    label nMigrated() const { return returnReduce(processors_.nMigrated(), sumOp<label>()); }

    //- Cell sort, fluid, ghost and wall lists when forced or when the skin
    //  may be used up; else the ghosts brought up to date
    void update(sphFluidState& s, const boundaryModel& boundary, const bool force = false);

    //- A state copy's particles where they belong now: past a cyclic
    //  plane wrapped, off this processor's cells migrated (no ghosts)
    void place(sphFluidState& s);

    //- Visit the fluid particles and ghosts within reach of point c (on
    //  the grids of the last list build)
    template<class Visit>
    void forEachNear(const sphFluidState& s, const point& c, const scalar reach, const Visit& visit) const
    {
        grid_.forEachNear(c, reach, visit);
        if (s.nGhosts())
        {
            ghostGrid_.forEachNear(c, reach, [&](const label k) { visit(s.size() + k); });
        }
    }

    //- Cell containing p on this processor, -1 if outside its mesh
    label findCell(const point& p) const;

    //- Global mean and max of h over the fluid (all processors)
    static scalar meanH(const sphFluidState& s);
    static scalar maxH(const sphFluidState& s);
};

} // End namespace Foam

#endif
