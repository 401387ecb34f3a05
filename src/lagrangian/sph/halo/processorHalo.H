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
    Foam::processorHalo

Description
    A parallel run through OpenFOAM's decomposition (decomposePar, then
    mpirun sphFoam -parallel): each processor owns the fluid particles in
    its cells. At every neighbour-list build the particles that left them
    migrate to the processor whose cells hold them, and every particle
    (and periodic image) within reach of another processor's particles is
    referred to it as a ghost; the fluid state's haloExchange then
    refreshes those ghosts before each pass that reads them. The
    messages go through Pstream's PstreamBuffers: no MPI of our own.

SourceFiles
    processorHalo.C

\*---------------------------------------------------------------------------*/

#ifndef processorHalo_H
#define processorHalo_H

#include "polyMesh.H"
#include "boundBox.H"
#include "sphFluidState.H"
#include <functional>

namespace Foam
{

class processorHalo
{
    const polyMesh& mesh_;

    //- Cell of a point on this processor (-1: not in its cells)
    const std::function<label(const point&)> findCell_;

    //- Every processor's mesh bounding box: where a leaving particle may
    //  have gone
    List<boundBox> meshBoxes_;

    //- Particles this processor sent away, in all
    label nMigrated_;

public:

    processorHalo
    (
        const polyMesh& mesh,
        const std::function<label(const point&)>& findCell
    );

    //- A parallel run (else every call is a no-op)
    static bool active() { return Pstream::parRun(); }

    //- Particles no longer in this processor's cells move to the one
    //  whose cells hold them (one found in none stays: it is lost at the
    //  next write, as in a serial run); s holds no ghosts
    void migrate(sphFluidState& s);

    //- The particles, and the periodic images (imageSource[k] shifted by
    //  imageShift[k]), within reach of another processor's particles are
    //  sent to it; send holds them per processor. Received: each
    //  processor's ghosts from recvStart[proc] on, at xRecv (shifted),
    //  with their shifts
    void refer
    (
        const sphFluidState& s,
        const labelList& imageSource,
        const vectorField& imageShift,
        const scalar reach,
        labelListList& send,
        labelList& recvStart,
        pointField& xRecv,
        vectorField& shiftRecv
    ) const;

    label nMigrated() const { return nMigrated_; }
};

} // End namespace Foam

#endif
