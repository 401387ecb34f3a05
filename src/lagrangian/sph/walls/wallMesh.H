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
    Foam::wallMesh

Description
    The mesh the walls and cyclic planes are taken from: in a parallel run
    the undecomposed case's (its constant/polyMesh, which decomposePar
    leaves in place), so every processor samples the same boundary
    particles and wall triangles as a serial run and each keeps those
    within reach of its own cells; serial: the case's mesh itself.

SourceFiles
    wallMesh.C

\*---------------------------------------------------------------------------*/

#ifndef wallMesh_H
#define wallMesh_H

#include "polyMesh.H"
#include "Time.H"

namespace Foam
{

class wallMesh
{
    autoPtr<Time> time_;
    autoPtr<polyMesh> global_;
    const polyMesh& mesh_;

public:

    explicit wallMesh(const polyMesh& mesh);

    //- The whole case's mesh
    const polyMesh& operator()() const { return global_.valid() ? *global_ : mesh_; }
};

} // End namespace Foam

#endif
