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
    Foam::cloudFunctions::cloudProbes

Description
    The cloud function `probes`: the cloud's fields sampled at points after
    every step, written as OpenFOAM's `probes` function object writes them
    (postProcessing/<entry name>/<start time>/<field>, one line a step,
    `#` headers with the locations), so the same scripts read the SPH run
    and its interFoam twin. A value is the Shepard sum over the fluid,
    sum_j V_j f_j W(r_j, h_j)/sum_j V_j W(r_j, h_j), so a probe on a wall
    reads the fluid beside it; 0 where no particle reaches (a dry wall:
    zero gauge pressure). A restart writes a new start-time directory.

        cloudFunctions
        {
            probes { fields (p); probeLocations ((1.61 0.016 0) (1.61 0.1 0)); }
        }                   // fields: any of p rho U (default (p))

SourceFiles
    cloudProbes.C

\*---------------------------------------------------------------------------*/

#ifndef cloudProbes_H
#define cloudProbes_H

#include "cloudFunction.H"
#include "pointField.H"
#include "scalarField.H"
#include "vectorField.H"
#include "wordList.H"
#include "PtrList.H"
#include "OFstream.H"

namespace Foam
{

class sphFluidState;
class sphKernelTable;

namespace cloudFunctions
{

class cloudProbes
:
    public cloudFunction
{
    //- The entry's name: the output folder
    const word name_;
    pointField points_;
    wordList fields_;
    PtrList<OFstream> files_;

public:

    TypeName("probes");

    //- FatalIOError for an unknown field or a probe outside the mesh
    cloudProbes(const dictionary& dict, const sphCloud& cloud);

    //- Shepard values of p, rho and U at the points; weight: the sum of
    //  V_j W (0: no particle in reach)
    static void interpolate
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const pointField& points,
        scalarField& p,
        scalarField& rho,
        vectorField& U,
        scalarField& weight
    );

    //- Write one line per field at the current time
    virtual void postStep(const pressureSolver&);

    //- Open the output files
    virtual void open();
};

} // End namespace cloudFunctions
} // End namespace Foam

#endif
