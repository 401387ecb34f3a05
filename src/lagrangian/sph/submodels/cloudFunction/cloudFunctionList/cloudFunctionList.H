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
    Foam::cloudFunctionList

Description
    The cloud's functions (OpenFOAM's CloudFunctionObjectList), from
    `cloudFunctions` in its properties:

        cloudFunctions
        {
            probes          { fields (p); probeLocations ((1.61 0.016 0)); }
            eulerianFields  {}          // alpha, U, p of the cloud on the mesh
            wallParticles   { enabled false; }
        }

    progress, regime, wallParticles and controlParticles run unless an
    entry says `enabled false`; probes and eulerianFields when listed.
    An entry's name is its type unless it gives `type` (two probes
    entries, say).

SourceFiles
    cloudFunctionList.C

\*---------------------------------------------------------------------------*/

#ifndef cloudFunctionList_H
#define cloudFunctionList_H

#include "cloudFunction.H"
#include "PtrList.H"

namespace Foam
{

class cloudFunctionList
:
    public PtrList<cloudFunction>
{
public:

    //- The functions of cloud.dict()'s cloudFunctions; the defaults where
    //  an entry does not switch them off
    explicit cloudFunctionList(const sphCloud& cloud);

    void open();
    void postStep(const pressureSolver& solver);
    void write() const;
    void summary(const pressureSolver& solver) const;
};

} // End namespace Foam

#endif
