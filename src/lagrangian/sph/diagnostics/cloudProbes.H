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
    Foam::cloudProbes

Description
    The cloud's fields sampled at points after every step, written like
    OpenFOAM's `probes` function object (postProcessing/probes/<start
    time>/<field>, one line per step, `#` headers with the locations), so
    the same scripts read the SPH run and its interFoam twin:

        probes
        {
            fields          (p);            // p rho U
            probeLocations  ((1.61 0.016 0) (1.61 0.1 0));
        }

    A value is the kernel-normalised (Shepard) sum over the fluid,
    sum_j V_j f_j W(r_j, h_j) / sum_j V_j W(r_j, h_j), so a probe on a wall
    reads the fluid beside it; 0 where no particle reaches the probe (a
    dry wall: zero gauge pressure). A restart writes a new directory named
    for its start time, as OpenFOAM's probes do.

SourceFiles
    cloudProbes.C

\*---------------------------------------------------------------------------*/

#ifndef cloudProbes_H
#define cloudProbes_H

#include "pointField.H"
#include "scalarField.H"
#include "vectorField.H"
#include "wordList.H"
#include "PtrList.H"
#include "OFstream.H"

namespace Foam
{

class sphCloud;
class sphFluidState;
class sphKernelTable;

class cloudProbes
{
    const sphCloud& cloud_;
    pointField points_;
    wordList fields_;
    PtrList<OFstream> files_;

public:

    //- Reads the cloud's `probes` dictionary (none: inactive) and opens
    //  the files; FatalIOError for an unknown field or a probe outside
    //  the mesh
    explicit cloudProbes(const sphCloud& cloud);

    bool active() const { return !points_.empty(); }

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
    void sample();

    //- Open the output files (once the inputs are all checked: a run
    //  refused for bad input leaves the case as it was)
    void open();
};

} // End namespace Foam

#endif
