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
    Foam::cloudFunctions::wallParticles

Description
    The cloud function `wallParticles` (on by default): the boundary
    particles the fluid feels, written as the cloud <cloud>Walls at every
    write time (positions, the mass each stands for, h, and the wall
    model's pressure, density and wall velocity where it has them), so
    foamToVTK and ParaView show the walls and their pressure beside the
    fluid.

SourceFiles
    wallParticles.C

\*---------------------------------------------------------------------------*/

#ifndef wallParticles_H
#define wallParticles_H

#include "cloudFunction.H"

namespace Foam
{

class wallCloudWriter;

namespace cloudFunctions
{

class wallParticles
:
    public cloudFunction
{
    //- Placed at the first write
    mutable autoPtr<wallCloudWriter> writer_;

public:

    TypeName("wallParticles");

    wallParticles(const dictionary& dict, const sphCloud& cloud);

    ~wallParticles();

    virtual void write() const;
};

} // End namespace cloudFunctions
} // End namespace Foam

#endif
