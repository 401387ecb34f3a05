/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    A one-cell box mesh [0,L]^3 built in memory, all six faces in one wall
    patch: enough for the models that need a polyMesh. No case files read.
\*---------------------------------------------------------------------------*/

#ifndef sphUnitTests_testMesh_H
#define sphUnitTests_testMesh_H

#include "Time.H"
#include "polyMesh.H"
#include "wallPolyPatch.H"

namespace sphTest
{

inline Foam::Time& testTime()
{
    static Foam::autoPtr<Foam::Time> runTime(Foam::Time::New());
    return *runTime;
}

//- Box [0, L.x] x [0, L.y] x [0, L.z], one hex cell, outward-numbered faces
inline Foam::autoPtr<Foam::polyMesh> boxMesh(const Foam::vector& L)
{
    using namespace Foam;
    pointField pts(8);
    for (label i = 0; i < 8; ++i)
    {
        // 0..3 bottom (z = 0) counter-clockwise from the origin, 4..7 top
        const label b = i % 4;
        pts[i] = point
        (
            (b == 1 || b == 2) ? L.x() : 0,
            (b == 2 || b == 3) ? L.y() : 0,
            i < 4 ? 0 : L.z()
        );
    }
    faceList faces
    {
        face{0, 3, 2, 1}, face{4, 5, 6, 7},     // z = 0, z = L
        face{0, 1, 5, 4}, face{3, 7, 6, 2},     // y = 0, y = L
        face{0, 4, 7, 3}, face{1, 2, 6, 5}      // x = 0, x = L
    };
    autoPtr<polyMesh> mesh
    (
        new polyMesh
        (
            IOobject
            (
                polyMesh::defaultRegion,
                testTime().constant(),
                testTime(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            std::move(pts),
            std::move(faces),
            labelList(6, Zero),
            labelList(),
            false
        )
    );
    List<polyPatch*> patches
    {
        new wallPolyPatch
        (
            "walls", 6, 0, 0, mesh->boundaryMesh(), wallPolyPatch::typeName
        )
    };
    mesh->addPatches(patches);
    return mesh;
}

} // End namespace sphTest

#endif
