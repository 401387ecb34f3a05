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

#include "wallMesh.H"
#include "OSspecific.H"

Foam::wallMesh::wallMesh(const polyMesh& mesh)
:
    mesh_(mesh)
{
    if (!Pstream::parRun()) return;
    const Time& runTime = mesh.time();
    const fileName root(runTime.rootPath()/runTime.globalCaseName());
    if (!isFile(root/"constant"/"polyMesh"/"faces") && !isFile(root/"constant"/"polyMesh"/"faces.gz"))
    {
        FatalErrorInFunction
            << "a parallel run samples the walls on the undecomposed mesh: "
            << root/"constant"/"polyMesh" << " is missing (decomposePar"
            << " leaves it; keep it, or run blockMesh there again)"
            << exit(FatalError);
    }
    time_.reset
    (
        new Time
        (
            Time::controlDictName, runTime.rootPath(), runTime.globalCaseName(),
            "system", "constant", false, false
        )
    );
    global_.reset
    (
        new polyMesh
        (
            IOobject
            (
                polyMesh::defaultRegion, time_->constant(), *time_,
                IOobject::MUST_READ, IOobject::NO_WRITE
            )
        )
    );
}
