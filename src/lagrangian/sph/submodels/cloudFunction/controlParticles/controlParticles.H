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
    Foam::cloudFunctions::controlParticles

Description
    The cloud function `controlParticles` (on by default, with control):
    the control particles written as a second cloud, <cloud>Control
    (positions, U, h), which ParaView shows with the fluid. (Their starting
    points, which a restart reads, are the cloud's own state and written
    whatever this says.)

SourceFiles
    controlParticles.C

\*---------------------------------------------------------------------------*/

#ifndef controlParticles_H
#define controlParticles_H

#include "cloudFunction.H"

namespace Foam
{
namespace cloudFunctions
{

class controlParticles
:
    public cloudFunction
{

public:

    TypeName("controlParticles");

    controlParticles(const dictionary& dict, const sphCloud& cloud);

    virtual void write() const;
};

} // End namespace cloudFunctions
} // End namespace Foam

#endif
