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
    Foam::wallSampler

Description
    Samples points on the faces of a mesh's wall patches at a given spacing,
    half a spacing in from every face edge so neighbouring faces join up
    evenly; any blockMesh or snappyHexMesh geometry becomes a container.
    In 2D only the line where a face meets the mid-plane is sampled.

SourceFiles
    wallSampler.C

\*---------------------------------------------------------------------------*/

#ifndef wallSampler_H
#define wallSampler_H

#include "polyMesh.H"
#include "pointField.H"

namespace Foam
{

class wallSampler
{
public:

    //- Wall patch indices of the mesh
    static labelList wallPatches(const polyMesh& mesh);

    //- Sample points on all wall faces
    static pointField sample
    (
        const polyMesh& mesh,
        const scalar spacing,
        const label emptyDir,
        const scalar midPlane
    );

    //- Lattice points (spacing dx, aligned with sphInit's fluid lattice:
    //  origin at the mesh's lower corner + dx/2) outside the mesh within
    //  distance thickness of a wall face: dummy-particle layers behind the
    //  walls, corners filled, for any mesh
    static pointField layers
    (
        const polyMesh& mesh,
        const scalar dx,
        const scalar thickness,
        const label emptyDir,
        const scalar midPlane
    );

    //- True if p (on the face plane) lies inside the face polygon
    static bool insideFace
    (
        const point& p,
        const point& c,
        const vector& n,
        const UList<point>& facePoints,
        const scalar tol
    );
};

} // End namespace Foam

#endif
