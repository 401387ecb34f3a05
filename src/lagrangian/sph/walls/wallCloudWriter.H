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
    Foam::wallCloudWriter

Description
    Writes the boundary particles as an OpenFOAM cloud of passive particles
    (time/lagrangian/<name>, coordinates, positions and fields), so
    foamToVTK, reconstructPar and ParaView's reader show them like the
    fluid. They lie behind the walls, outside every cell: each is given the
    tet of its nearest cell it is least far outside, and barycentric
    coordinates there that reach out of the tet (a linear map, so
    particle::position() gives the point back). In parallel each is written
    by the processor with the nearest cell centre (lowest rank on a tie),
    so a reconstructed case has every one once.

SourceFiles
    wallCloudWriter.C

\*---------------------------------------------------------------------------*/

#ifndef wallCloudWriter_H
#define wallCloudWriter_H

#include "polyMesh.H"
#include "barycentric.H"
#include "HashTable.H"

namespace Foam
{

class wallCloudWriter
{
    // Private data

        const polyMesh& mesh_;

        //- The boundary particles this processor writes, and where
        labelList written_;
        labelList cell_, tetFace_, tetPt_;
        List<barycentric> coords_;

public:

    //- Place the boundary particles x (all of them, on every processor)
    wallCloudWriter(const polyMesh& mesh, const UList<point>& x);

    //- Write the cloud <name> at the mesh's current time: positions and
    //  each field of the boundary particles (sized as x; others skipped)
    void write
    (
        const word& name,
        const HashTable<const scalarField*>& scalars,
        const HashTable<const vectorField*>& vectors
    ) const;

    //- The boundary particles this processor writes
    const labelList& written() const { return written_; }
};

} // End namespace Foam

#endif
